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
    Foam::fv::slopeForce

Group
    grpGranularMixture

Description
    The along-slope share of gravity on a layer that is periodic along the
    slope: the body force rho a, with rho the solver's mixture density, in
    the momentum equation of the velocity field.  On an incline of angle
    theta, constant/g holds the normal share (0 0 -g cos(theta)), which the
    p_rgh formulation can carry across periodic (cyclic) patches, and
    this option the share along the slope, a = (g sin(theta) 0 0), which
    it cannot (rho g.x is not periodic).

    Unlike a fixed force per volume (vectorSemiImplicitSource with rho_b g
    sin(theta)), rho a follows the density where it changes: a dilating
    granular layer (dilatancyModel) is driven by its own weight.

Usage
    In constant/fvOptions:
    \table
        Property     | Description                          | Required | Default
        type         | slopeForce                           | yes      |
        fields       | the velocity field, one name         | yes      |
        acceleration | a [m/s2], dimension-checked          | yes      |
    \endtable

    \verbatim
    slope
    {
        type            slopeForce;
        fields          (U);
        acceleration    (4.756 0 0);   // g sin(29 deg)
    }
    \endverbatim

    The option needs a solver that adds its sources with the density
    (fvOptions(rho, U), as granularDarcyFoam does); without the density it
    stops with a fatal error.

SourceFiles
    slopeForce.C

\*---------------------------------------------------------------------------*/

#ifndef slopeForce_H
#define slopeForce_H

#include "fvOption.H"
#include "dimensionedVector.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace fv
{

/*---------------------------------------------------------------------------*\
                         Class slopeForce Declaration
\*---------------------------------------------------------------------------*/

class slopeForce
:
    public option
{
    // Private data

        //- The acceleration along the slope [m/s2]
        dimensionedVector a_;


public:

    //- Runtime type information
    TypeName("slopeForce");


    // Constructors

        //- Construct from the option's dictionary
        slopeForce
        (
            const word& name,
            const word& modelType,
            const dictionary& dict,
            const fvMesh& mesh
        );


    //- Destructor
    virtual ~slopeForce() = default;


    // Member Functions

        //- Without the density: a fatal error (rho a needs rho)
        virtual void addSup(fvMatrix<vector>& eqn, const label fieldi);

        //- Add rho a to the momentum equation
        virtual void addSup
        (
            const volScalarField& rho,
            fvMatrix<vector>& eqn,
            const label fieldi
        );

        //- Read the acceleration again
        virtual bool read(const dictionary& dict);
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace fv
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
