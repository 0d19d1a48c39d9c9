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

Namespace
    Foam::granularHydrostatics

Group
    grpGranularMixture

Description
    The hydrostatic pressure of a granular column at rest, used to start
    granularDarcyFoam (docs/physics.md: "initialise the pressure
    hydrostatically"; without it the first steps see p = 0, hence
    eta = etaMin, in the whole bed):
    \f[
        p = \rho_b |g| \max(h_s - h, 0)\ \min(\max(\alpha, 0), 1),
        \qquad h = -x \cdot \hat g,
    \f]
    with rho_b = phib rhoP the bulk density of the grains (not rhoP, and
    not the mixture density: the air's weight is not carried by the
    grains), h the height of the cell centre against gravity and h_s the
    fill height, taken as the highest cell centre with alpha > 0.5 (over
    all processors).  h_s is thus the centre of the top granular cell,
    half a cell below the free surface of a fill that ends on a cell face:
    there p is rho_b |g| dx/2 lower than rho_b |g| (H - h) with the
    true fill height H (tests/unit/Test-granularMixture checks both).
    The alpha factor (alphaWeighted) makes the pressure vanish in the air
    and leaves a partly filled cell with its share; without it (the
    diagnostic viscosity of validation/silo2D-stability) p is the column's
    pressure wherever the cell lies below h_s.

Usage
    \verbatim
    const scalar hs = granularHydrostatics::pressure(p, alpha1, g, rhoG);
    p_rgh = p - rho*gh;
    \endverbatim

    The solver does this at a fresh start unless PIMPLE's
    hydrostaticInitialisation is false (default true) or p was read.

SourceFiles
    granularHydrostatics.C

\*---------------------------------------------------------------------------*/

#ifndef granularHydrostatics_H
#define granularHydrostatics_H

#include "volFields.H"
#include "dimensionedVector.H"
#include "dimensionedScalar.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace granularHydrostatics
{

//- Height of the cell centres against gravity, h = -C . g/|g| [m]
tmp<scalarField> cellHeight(const fvMesh& mesh, const vector& g);

//- Fill height h_s: the highest cell centre (h) with alpha > alphaFill,
//  reduced over all processors; -GREAT when no cell has grains
scalar fillHeight
(
    const volScalarField& alpha,
    const vector& g,
    const scalar alphaFill = 0.5
);

//- Set the cell values of p to the granular column's hydrostatic pressure
//  rhoG |g| max(h_s - h, 0) (times alpha clipped to [0, 1] if
//  alphaWeighted), correct its boundary conditions, and return h_s
scalar pressure
(
    volScalarField& p,
    const volScalarField& alpha,
    const dimensionedVector& g,
    const dimensionedScalar& rhoG,
    const bool alphaWeighted = true
);

} // End namespace granularHydrostatics
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
