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

Application
    checkReconstruct

Description
    Checks, on the case's mesh, the operators that the solver's
    pressure-velocity coupling composes, as this project compiles them:
    fvc::reconstruct(fvc::flux(U0)) = U0 for a uniform U0 (exact on any
    mesh), the same for a linear field in the interior of a mesh of equal
    parallelepipeds, and the tmp-reusing expression
    inv(tmp<volTensorField>) & tmp<volVectorField> against the same product
    of named fields.

    With OpenFOAM v1912's __restrict__ field loops and GCC 12 the reused
    tmp storage gives wrong components on non-orthogonal meshes (1e4 x U0
    in some cells); etc/bashrc compiles the project with -D__restrict__=.
    Prints PASS/FAIL lines for bin/test (tests/skewMesh).

Usage
    checkReconstruct [-case dir] [-linear]

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "unitTest.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

int main(int argc, char *argv[])
{
    argList::addBoolOption
    (
        "linear",
        "also check a linear field (mesh of equal parallelepipeds)"
    );
    #include "setRootCase.H"
    #include "createTime.H"
    #include "createMesh.H"

    const volVectorField& C = mesh.C();
    const surfaceVectorField SfHat(mesh.Sf()/mesh.magSf());

    // Uniform field: its flux reconstructs exactly on any mesh
    const vector U0(0.3, -0.7, 1.1);
    volVectorField U
    (
        IOobject("U0", runTime.timeName(), mesh),
        mesh,
        dimensionedVector("U0", dimVelocity, U0),
        "fixedValue"
    );
    const surfaceScalarField phi(fvc::flux(U));

    const volVectorField Ur(fvc::reconstruct(phi));
    scalar errR = 0;
    forAll(Ur, celli)
    {
        errR = max(errR, mag(Ur[celli] - U0)/mag(U0));
    }
    unitTest::check
    (
        "fvc::reconstruct(fvc::flux(U0)) = U0 in every cell",
        errR < 1e-12,
        "max relative error " + std::to_string(errR)
    );

    // The same expression, with and without the tmp operands reused
    const volVectorField Ut
    (
        inv(fvc::surfaceSum(SfHat*mesh.Sf())) & fvc::surfaceSum(SfHat*phi)
    );
    const volTensorField T(fvc::surfaceSum(SfHat*mesh.Sf()));
    const volVectorField B(fvc::surfaceSum(SfHat*phi));
    const volTensorField invT(inv(T));
    const volVectorField Un(invT & B);
    scalar errT = 0;
    forAll(Ut, celli)
    {
        errT = max(errT, mag(Ut[celli] - Un[celli])/mag(U0));
    }
    unitTest::check
    (
        "inv(tmp tensor) & tmp vector = the same product of named fields",
        errT < 1e-12,
        "max relative difference " + std::to_string(errT)
    );

    if (args.found("linear"))
    {
        const tensor A(1, 2, 3, -4, 5, 6, 7, -8, 9);
        volVectorField V
        (
            IOobject("V", runTime.timeName(), mesh),
            mesh,
            dimensionedVector("zero", dimVelocity, Zero),
            "fixedValue"
        );
        V.primitiveFieldRef() = (A & C.primitiveField());
        forAll(V.boundaryField(), patchi)
        {
            V.boundaryFieldRef()[patchi] == (A & C.boundaryField()[patchi]);
        }
        const volVectorField Vr(fvc::reconstruct(fvc::flux(V)));
        scalar errL = 0;
        label nInterior = 0;
        forAll(Vr, celli)
        {
            bool interior = true;
            for (const label facei : mesh.cells()[celli])
            {
                interior = interior && mesh.isInternalFace(facei);
            }
            if (interior)
            {
                ++nInterior;
                errL = max
                (
                    errL,
                    mag(Vr[celli] - (A & C[celli]))/(mag(A & C[celli]) + SMALL)
                );
            }
        }
        unitTest::check
        (
            "reconstruct(flux(A x)) = A x in " + std::to_string(nInterior)
          + " interior cells",
            nInterior > 0 && errL < 1e-9,
            "max relative error " + std::to_string(errL)
        );
    }

    // Mesh facts for the log
    Info<< "cells " << mesh.nCells() << nl << endl;

    return unitTest::nFail ? 1 : 0;
}

// ************************************************************************* //
