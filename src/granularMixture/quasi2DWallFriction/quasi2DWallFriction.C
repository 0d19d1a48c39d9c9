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


\*---------------------------------------------------------------------------*/

#include "quasi2DWallFriction.H"
#include "checkedEntries.H"
#include "fvmSup.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::quasi2DWallFriction::quasi2DWallFriction
(
    const dictionary& granularProperties
)
:
    active_(granularProperties.found(dictName())),
    W_("W", dimLength, GREAT),
    muW_("muW", dimless, Zero),
    uSmall_("uSmall", dimVelocity, 1e-6)
{
    if (active_)
    {
        const dictionary& wf = granularProperties.subDict(dictName());
        W_ = checkedEntries::get(wf, "W", dimLength,
            checkedEntries::positive());
        muW_ = checkedEntries::get(wf, "muW", dimless,
            checkedEntries::nonNegative());
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::tmp<Foam::volScalarField> Foam::quasi2DWallFriction::coeff
(
    const volScalarField& alpha,
    const volScalarField& p,
    const volVectorField& U
) const
{
    // The expression the solver had inline (UEqn.H), operand for operand,
    // so that the result is the same to the last bit
    return
        alpha*2*muW_*max(p, dimensionedScalar(dimPressure, Zero))
       /(W_*(mag(U) + uSmall_));
}


Foam::tmp<Foam::fvVectorMatrix> Foam::quasi2DWallFriction::Sp
(
    const volScalarField& alpha,
    const volScalarField& p,
    volVectorField& U
) const
{
    return fvm::Sp(coeff(alpha, p, U), U);
}


void Foam::quasi2DWallFriction::writeData(Ostream& os) const
{
    if (active_)
    {
        os  << "    quasi-2D wall friction: W " << W_.value()
            << " m, muW " << muW_.value() << nl;
    }
}


// ************************************************************************* //
