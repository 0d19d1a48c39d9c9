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
    Foam::permeabilityModels::constant

Group
    grpForchheimerDrag

Description
    User-given constant permeabilities, independent of phi and d (for the
    paper's dimensionless runs, where zeta = kappa_v rho sqrt(g/L)/eta_f).
    Without kappaI the law is Darcy-only.

Usage
    \table
        Property | Description                  | Required | Default
        kappaV   | viscous permeability [m2]    | yes      |
        kappaI   | inertial permeability [m2]   | no       | infinite
    \endtable

    \verbatim
    permeabilityModel constant;
    constantCoeffs { kappaV 2.5e-10; kappaI 1e-8; }
    \endverbatim

SourceFiles
    constant.C

\*---------------------------------------------------------------------------*/

#ifndef permeabilityModels_constant_H
#define permeabilityModels_constant_H

#include "permeabilityModel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace permeabilityModels
{

/*---------------------------------------------------------------------------*\
                          Class constant Declaration
\*---------------------------------------------------------------------------*/

class constant
:
    public permeabilityModel
{
    // Private Data

        scalar kappaV_;
        scalar invKappaI_;


public:

    //- Runtime type information
    TypeName("constant");


    // Constructors

        explicit constant(const dictionary& dict);


    //- Destructor
    virtual ~constant() = default;


    // Member Functions

        //- Names of the coefficients in <model>Coeffs
        virtual wordList coeffNames() const
        {
            return wordList({"kappaV", "kappaI"});
        }

        //- Write " kappaV <kappaV> kappaI <kappaI or inf>"
        virtual void writeCoeffs(Ostream& os) const
        {
            os  << " kappaV " << kappaV_ << " kappaI ";
            if (invKappaI_ > 0) { os << 1/invKappaI_; } else { os << "inf"; }
        }

        virtual scalar kappaV(const scalar, const scalar) const
        {
            return kappaV_;
        }

        virtual scalar invKappaI(const scalar, const scalar) const
        {
            return invKappaI_;
        }

        virtual bool darcyOnly() const { return invKappaI_ == 0; }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace permeabilityModels
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
