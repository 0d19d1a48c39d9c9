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
    Foam::permeabilityModel

Group
    grpForchheimerDrag

Description
    Abstract base class of the permeability laws of a bed of grains of
    diameter d at volume fraction phi: the viscous (Darcy) permeability
    kappa_v and the inertial permeability kappa_i of the Forchheimer law
    (Zhou et al. 2019, Eqs. 8, 11)

    \f[
        -\nabla p_f = \frac{\eta_f}{\kappa_v} w
                    + \frac{\rho_f d}{\kappa_i} |w| w
    \f]

    kappa_i is handled through its inverse, zero for a Darcy-only law.

Usage
    \table
        Property          | Description                  | Required | Default
        permeabilityModel | Ergun, Darcy or constant     | yes      |
        \<type\>Coeffs    | coefficients of the law      | no       |
    \endtable

See also
    Foam::permeabilityModels::Ergun
    Foam::permeabilityModels::Darcy
    Foam::permeabilityModels::constant
    Foam::ForchheimerDrag

SourceFiles
    permeabilityModel.C

\*---------------------------------------------------------------------------*/

#ifndef permeabilityModel_H
#define permeabilityModel_H

#include "dictionary.H"
#include "runTimeSelectionTables.H"
#include "autoPtr.H"
#include "error.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                      Class permeabilityModel Declaration
\*---------------------------------------------------------------------------*/

class permeabilityModel
{
protected:

    // Protected Data

        //- Coefficients dictionary
        dictionary coeffs_;


    // Protected Member Functions

        //- Stop if the volume fraction is not in (0, 1)
        static void checkPhi(const scalar phi, const char* law);


public:

    //- Runtime type information
    TypeName("permeabilityModel");


    // Declare run-time constructor selection table

        declareRunTimeSelectionTable
        (
            autoPtr,
            permeabilityModel,
            dictionary,
            (const dictionary& dict),
            (dict)
        );


    // Constructors

        //- Construct from the dictionary holding 'permeabilityModel'
        explicit permeabilityModel(const dictionary& dict);

        //- No copy construct
        permeabilityModel(const permeabilityModel&) = delete;

        //- No copy assignment
        void operator=(const permeabilityModel&) = delete;


    // Selectors

        static autoPtr<permeabilityModel> New(const dictionary& dict);


    //- Destructor
    virtual ~permeabilityModel() = default;


    // Member Functions

        //- Viscous permeability kappa_v [m2] at volume fraction phi for
        //  grains of diameter d [m]
        virtual scalar kappaV(const scalar phi, const scalar d) const = 0;

        //- Inverse inertial permeability 1/kappa_i [1/m2]; 0 for Darcy
        virtual scalar invKappaI(const scalar phi, const scalar d) const = 0;

        //- Is the inertial (Forchheimer) term absent?
        virtual bool darcyOnly() const { return false; }

        //- Names of the coefficients in <model>Coeffs
        virtual wordList coeffNames() const { return wordList(); }

        //- Write the coefficients in use (for the solver's start-up
        //  statement), e.g. " A 150 B 1.75"
        virtual void writeCoeffs(Ostream&) const {}

        //- Keywords of dict read by the selected model: permeabilityModel
        //  and <model>Coeffs (or its coefficients, given at the top level)
        static wordList keywords(const dictionary& dict);
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
