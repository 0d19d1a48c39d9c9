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

#include "lookupGranularProperties.H"
#include "Time.H"

// * * * * * * * * * * * * * * * * Functions * * * * * * * * * * * * * * * * //

const Foam::dictionary* Foam::lookupGranularProperties
(
    const objectRegistry& obr,
    autoPtr<IOdictionary>& fromDisk
)
{
    const word name("granularProperties");

    // Inside the solver: its registered dictionary, as the solver read it
    if (obr.foundObject<IOdictionary>(name))
    {
        return &obr.lookupObject<IOdictionary>(name);
    }

    // Outside the solver (postProcess -func, another solver): nothing is
    // registered, so the file is read here, unregistered
    IOobject io
    (
        name,
        obr.time().constant(),
        obr,
        IOobject::MUST_READ,
        IOobject::NO_WRITE,
        false
    );

    if (io.typeHeaderOk<IOdictionary>(true))
    {
        fromDisk.reset(new IOdictionary(io));
        return fromDisk.get();
    }

    return nullptr;
}


// ************************************************************************* //
