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
    Foam::granularFrictionWallFvPatchVectorField

Group
    grpWallBoundaryConditions

Description
    Coulomb wall friction for the granular phase: the grains slip along the
    wall when the bulk shear stress next to it exceeds mu_w p, and stick
    otherwise (the wall law behind Eq. 14 of Zhou et al. 2019, here as a
    boundary condition for full-3D runs instead of the quasi-2D source
    term).  The air (alpha = 0) sticks (no-slip).

    With the wall-adjacent cell's tangential velocity u_t at distance
    delta = 1/deltaCoeffs, the bulk viscosity eta and the mechanical
    pressure p >= 0 there, the wall velocity u_w solves
    eta (u_t - u_w)/delta = mu_w p when the grains slip:

    \f[
        s = \max\left(0, 1 - \frac{\mu_w p \delta}{\eta |u_t|}\right), \qquad
        u_w = s\,u_t, \qquad
        \mathrm{valueFraction} = 1 - \alpha s
    \f]

    (partialSlip with refValue 0: valueFraction 1 is no-slip, 0 is free
    slip).  The normal velocity is zero.  The fields are taken from the
    previous iteration (explicit coupling).

Usage
    \table
        Property | Description                                 | Required | Default
        muW      | wall friction coefficient, in [0, 2]        | yes      |
        p        | mechanical pressure field [Pa]              | no       | p
        eta      | granular (mixture) viscosity field [Pa s]   | no       | eta
        alpha    | grain volume-fraction indicator             | no       | alpha.grains
    \endtable

    \verbatim
    frontAndBack
    {
        type        granularFrictionWall;
        muW         0.1;
        value       uniform (0 0 0);
    }
    \endverbatim

SourceFiles
    granularFrictionWallFvPatchVectorField.C

\*---------------------------------------------------------------------------*/

#ifndef granularFrictionWallFvPatchVectorField_H
#define granularFrictionWallFvPatchVectorField_H

#include "partialSlipFvPatchFields.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*            Class granularFrictionWallFvPatchVectorField Declaration
\*---------------------------------------------------------------------------*/

class granularFrictionWallFvPatchVectorField
:
    public partialSlipFvPatchVectorField
{
    // Private data

        //- Wall friction coefficient
        scalar muW_;

        //- Names of the pressure, viscosity and volume-fraction fields
        word pName_;
        word etaName_;
        word alphaName_;


public:

    //- Runtime type information
    TypeName("granularFrictionWall");


    // Constructors

        //- Construct from patch and internal field
        granularFrictionWallFvPatchVectorField
        (
            const fvPatch&,
            const DimensionedField<vector, volMesh>&
        );

        //- Construct from patch, internal field and dictionary
        granularFrictionWallFvPatchVectorField
        (
            const fvPatch&,
            const DimensionedField<vector, volMesh>&,
            const dictionary&
        );

        //- Construct by mapping onto a new patch
        granularFrictionWallFvPatchVectorField
        (
            const granularFrictionWallFvPatchVectorField&,
            const fvPatch&,
            const DimensionedField<vector, volMesh>&,
            const fvPatchFieldMapper&
        );

        //- Copy construct
        granularFrictionWallFvPatchVectorField
        (
            const granularFrictionWallFvPatchVectorField&
        );

        //- Copy construct setting internal field reference
        granularFrictionWallFvPatchVectorField
        (
            const granularFrictionWallFvPatchVectorField&,
            const DimensionedField<vector, volMesh>&
        );

        virtual tmp<fvPatchVectorField> clone() const
        {
            return tmp<fvPatchVectorField>
            (
                new granularFrictionWallFvPatchVectorField(*this)
            );
        }

        virtual tmp<fvPatchVectorField> clone
        (
            const DimensionedField<vector, volMesh>& iF
        ) const
        {
            return tmp<fvPatchVectorField>
            (
                new granularFrictionWallFvPatchVectorField(*this, iF)
            );
        }


    // Member functions

        //- Slip fraction s on each face (0 stick, 1 free slip)
        tmp<scalarField> slipFraction() const;

        //- Update valueFraction from the Coulomb balance
        virtual void updateCoeffs();

        //- Write
        virtual void write(Ostream&) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
