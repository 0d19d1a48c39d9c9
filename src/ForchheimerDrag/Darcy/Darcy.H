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
    Foam::permeabilityModels::Darcy

Group
    grpForchheimerDrag

Description
    Darcy-only drag: Ergun's viscous permeability, no inertial term
    (kappa_i infinite), as in the paper's simulations (Sec. III B).

Usage
    \verbatim
    permeabilityModel Darcy;
    DarcyCoeffs { A 150; }     // optional
    \endverbatim

SourceFiles
    Darcy.C

\*---------------------------------------------------------------------------*/

#ifndef permeabilityModels_Darcy_H
#define permeabilityModels_Darcy_H

#include "Ergun.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace permeabilityModels
{

/*---------------------------------------------------------------------------*\
                            Class Darcy Declaration
\*---------------------------------------------------------------------------*/

class Darcy
:
    public Ergun
{
public:

    //- Runtime type information
    TypeName("Darcy");


    // Constructors

        explicit Darcy(const dictionary& dict);


    //- Destructor
    virtual ~Darcy() = default;


    // Member Functions

        virtual scalar invKappaI(const scalar, const scalar) const
        {
            return 0;
        }

        virtual bool darcyOnly() const { return true; }

        //- Only A: a B in DarcyCoeffs would be silently unused
        virtual wordList coeffNames() const
        {
            return wordList({"A"});
        }

        //- Write " A <A>" (no inertial term)
        virtual void writeCoeffs(Ostream& os) const
        {
            os  << " A " << A_;
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace permeabilityModels
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
