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

#include "orificeFlux.H"
#include "volFields.H"
#include "surfaceFields.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::orificeFlux::orificeFlux(const fvMesh& mesh)
:
    mesh_(mesh),
    patchNames_(),
    patchIDs_()
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::orificeFlux::read(const dictionary& dict)
{
    patchNames_ = dict.get<wordRes>("patches");

    const polyBoundaryMesh& pbm = mesh_.boundaryMesh();

    if (patchNames_.empty())
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'patches' in dictionary " << dict.name()
            << " is empty" << nl
            << "Valid patch names: " << flatOutput(pbm.names())
            << exit(FatalIOError);
    }

    // Every entry must match at least one patch (or patch group)
    for (const wordRe& re : patchNames_)
    {
        if (pbm.patchSet(wordReList(1, re), false, true).empty())
        {
            FatalIOErrorInFunction(dict)
                << "Entry 'patches' in dictionary " << dict.name()
                << ": no patch matches " << re << nl
                << "Valid patch names: " << flatOutput(pbm.names())
                << exit(FatalIOError);
        }
    }

    patchIDs_ = pbm.patchSet(patchNames_, false, true).sortedToc();

    for (const label patchi : patchIDs_)
    {
        if (pbm[patchi].coupled())
        {
            FatalIOErrorInFunction(dict)
                << "Entry 'patches' in dictionary " << dict.name()
                << ": patch " << pbm[patchi].name()
                << " is coupled (type " << pbm[patchi].type()
                << "); grains cannot leave through it"
                << exit(FatalIOError);
        }
    }
}


Foam::wordList Foam::orificeFlux::patchNames() const
{
    return wordList(mesh_.boundaryMesh().names(), patchIDs_);
}


Foam::scalarField Foam::orificeFlux::patchOutflow
(
    const scalar factor,
    const volScalarField& alpha,
    const surfaceScalarField* alphaPhiPtr,
    const surfaceScalarField* phiPtr
) const
{
    const polyBoundaryMesh& pbm = mesh_.boundaryMesh();
    scalarField patchOut(pbm.size(), Zero);

    forAll(pbm, patchi)
    {
        if (pbm[patchi].coupled())
        {
            continue;
        }

        if (alphaPhiPtr)
        {
            patchOut[patchi] =
                factor*sum(alphaPhiPtr->boundaryField()[patchi]);
        }
        else
        {
            patchOut[patchi] =
                factor
               *sum
                (
                    alpha.boundaryField()[patchi]
                   *phiPtr->boundaryField()[patchi]
                );
        }
    }

    Pstream::listCombineGather(patchOut, plusEqOp<scalar>());
    Pstream::listCombineScatter(patchOut);

    return patchOut;
}


Foam::scalar Foam::orificeFlux::mass
(
    const scalar factor,
    const volScalarField& alpha
) const
{
    return factor*gSum(alpha.primitiveField()*mesh_.V().field());
}


// ************************************************************************* //
