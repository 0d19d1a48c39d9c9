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

#include "granularHydrostatics.H"

// * * * * * * * * * * * * * * * Global Functions  * * * * * * * * * * * * * //

Foam::tmp<Foam::scalarField> Foam::granularHydrostatics::cellHeight
(
    const fvMesh& mesh,
    const vector& g
)
{
    const vector gHat(g/max(mag(g), SMALL));
    return tmp<scalarField>::New(-(mesh.C().primitiveField() & gHat));
}


Foam::scalar Foam::granularHydrostatics::fillHeight
(
    const volScalarField& alpha,
    const vector& g,
    const scalar alphaFill
)
{
    const scalarField h(cellHeight(alpha.mesh(), g));
    scalar hs = -GREAT;
    forAll(alpha, celli)
    {
        if (alpha[celli] > alphaFill) { hs = max(hs, h[celli]); }
    }
    reduce(hs, maxOp<scalar>());
    return hs;
}


Foam::scalar Foam::granularHydrostatics::pressure
(
    volScalarField& p,
    const volScalarField& alpha,
    const dimensionedVector& g,
    const dimensionedScalar& rhoG,
    const bool alphaWeighted
)
{
    if (p.dimensions() != dimPressure || rhoG.dimensions() != dimDensity
     || g.dimensions() != dimAcceleration)
    {
        FatalErrorInFunction
            << "Expected p [Pa], g [m/s2] and a bulk density [kg/m3], got "
            << p.dimensions() << ", " << g.dimensions() << " and "
            << rhoG.dimensions() << exit(FatalError);
    }

    const scalarField h(cellHeight(p.mesh(), g.value()));
    const scalar hs = fillHeight(alpha, g.value());
    forAll(p, celli)
    {
        p[celli] = rhoG.value()*mag(g.value())*max(hs - h[celli], 0);
        if (alphaWeighted)
        {
            p[celli] *= min(max(alpha[celli], 0), 1);
        }
    }
    p.correctBoundaryConditions();
    return hs;
}


// ************************************************************************* //
