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
    Foam::airInjectionPressureFvPatchScalarField

Group
    grpInletBoundaryConditions

Description
    Pore-pressure condition at the top of a silo where air is injected at
    the volume flow rate Q_air(t) (Zhou et al. 2019, Eq. 16): the gas flux
    relative to the grains across the patch is the injected air minus the
    volume that the grains vacate, i.e. minus the mixture inflow of the VOF
    solver on this patch,

    \f[
        w_{in} = \frac{Q_{air}(t) + \sum_{patch} \phi}{S_{patch}}, \qquad
        \partial_n p_f = \frac{w_{in}}{K}
    \f]

    (sum phi < 0 for inflow), with K the gas mobility field (w = -K grad pf).
    Q_air = 0 is a closed top.  Q_air < 0 stops with an error.

Usage
    \table
        Property | Description                          | Required | Default
        Qair     | injected air volume flow rate [m3/s], Function1 of time | yes |
        phi      | mixture volumetric flux              | no       | phi
        K        | gas mobility field                   | no       | Kpf
        scale    | mesh-to-silo factor: Qair is for the whole silo, the patch sees Qair/scale (360/angle for a wedge) | no | 1
    \endtable

    \verbatim
    top
    {
        type        airInjectionPressure;
        Qair        constant 2e-4;      // 12 L/min
        value       uniform 0;
    }
    \endverbatim

SourceFiles
    airInjectionPressureFvPatchScalarField.C

\*---------------------------------------------------------------------------*/

#ifndef airInjectionPressureFvPatchScalarField_H
#define airInjectionPressureFvPatchScalarField_H

#include "fixedGradientFvPatchFields.H"
#include "Function1.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
            Class airInjectionPressureFvPatchScalarField Declaration
\*---------------------------------------------------------------------------*/

class airInjectionPressureFvPatchScalarField
:
    public fixedGradientFvPatchScalarField
{
    // Private Data

        //- Injected air volume flow rate [m3/s]
        autoPtr<Function1<scalar>> Qair_;

        //- Name of the mixture flux
        word phiName_;

        //- Name of the gas mobility field
        word KName_;

        //- Mesh-to-silo factor (the patch carries Qair/scale)
        scalar scale_;


public:

    //- Runtime type information
    TypeName("airInjectionPressure");


    // Constructors

        airInjectionPressureFvPatchScalarField
        (
            const fvPatch&,
            const DimensionedField<scalar, volMesh>&
        );

        airInjectionPressureFvPatchScalarField
        (
            const fvPatch&,
            const DimensionedField<scalar, volMesh>&,
            const dictionary&
        );

        airInjectionPressureFvPatchScalarField
        (
            const airInjectionPressureFvPatchScalarField&,
            const fvPatch&,
            const DimensionedField<scalar, volMesh>&,
            const fvPatchFieldMapper&
        );

        airInjectionPressureFvPatchScalarField
        (
            const airInjectionPressureFvPatchScalarField&
        );

        virtual tmp<fvPatchScalarField> clone() const
        {
            return tmp<fvPatchScalarField>
            (
                new airInjectionPressureFvPatchScalarField(*this)
            );
        }

        airInjectionPressureFvPatchScalarField
        (
            const airInjectionPressureFvPatchScalarField&,
            const DimensionedField<scalar, volMesh>&
        );

        virtual tmp<fvPatchScalarField> clone
        (
            const DimensionedField<scalar, volMesh>& iF
        ) const
        {
            return tmp<fvPatchScalarField>
            (
                new airInjectionPressureFvPatchScalarField(*this, iF)
            );
        }


    // Member Functions

        //- Injected air volume flow rate at the current time [m3/s]
        scalar Qair() const;

        //- Update the gradient
        virtual void updateCoeffs();

        //- Write
        virtual void write(Ostream&) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
