/*---------------------------------------------------------------------------*\
  =========                 |
  \\      /  F ield         | granularDarcyFoam: gas-assisted silo discharge
   \\    /   O peration     | on OpenFOAM v1912
    \\  /    A nd           |
     \\/     M anipulation  |
-------------------------------------------------------------------------------
    Copyright (C) 2026 granularDarcyFoam developers
-------------------------------------------------------------------------------
License
    This file is part of granularDarcyFoam, built on OpenFOAM.

    OpenFOAM is free software: you can redistribute it and/or modify it
    under the terms of the GNU General Public License as published by
    the Free Software Foundation, either version 3 of the License, or
    (at your option) any later version.  See <http://www.gnu.org/licenses/>.

Class
    Foam::permeabilityModels::Ergun

Group
    grpForchheimerDrag

Description
    Ergun's permeabilities of a bed of spheres (Zhou et al. 2019, Eq. 8):

    \f[
        \kappa_v = \frac{(1-\phi)^3 d^2}{A \phi^2}, \qquad
        \kappa_i = \frac{(1-\phi)^3 d^2}{B \phi}
    \f]

    with A = 150 and B = 1.75 by default.

Usage
    \verbatim
    permeabilityModel Ergun;
    ErgunCoeffs { A 150; B 1.75; }     // optional
    \endverbatim

SourceFiles
    Ergun.C

\*---------------------------------------------------------------------------*/

#ifndef permeabilityModels_Ergun_H
#define permeabilityModels_Ergun_H

#include "permeabilityModel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace permeabilityModels
{

/*---------------------------------------------------------------------------*\
                            Class Ergun Declaration
\*---------------------------------------------------------------------------*/

class Ergun
:
    public permeabilityModel
{
protected:

    // Protected Data

        //- Viscous constant (150)
        scalar A_;

        //- Inertial constant (1.75)
        scalar B_;


public:

    //- Runtime type information
    TypeName("Ergun");


    // Constructors

        explicit Ergun(const dictionary& dict);


    //- Destructor
    virtual ~Ergun() = default;


    // Member Functions

        //- Names of the coefficients in <model>Coeffs
        virtual wordList coeffNames() const
        {
            return wordList({"A", "B"});
        }

        //- Write " A <A> B <B>"
        virtual void writeCoeffs(Ostream& os) const
        {
            os  << " A " << A_ << " B " << B_;
        }

        virtual scalar kappaV(const scalar phi, const scalar d) const;

        virtual scalar invKappaI(const scalar phi, const scalar d) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace permeabilityModels
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
