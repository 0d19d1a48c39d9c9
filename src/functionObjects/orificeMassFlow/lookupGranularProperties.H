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

Function
    Foam::lookupGranularProperties

Description
    The dictionary constant/granularProperties for the function objects:
    the one the solver registered (granularDarcyFoam registers it on the
    mesh), looked up in the objectRegistry; read from the file only when
    it is not registered, i.e. when running outside the solver
    (postProcess -func, or another solver such as interFoam).

SourceFiles
    lookupGranularProperties.C

\*---------------------------------------------------------------------------*/

#ifndef lookupGranularProperties_H
#define lookupGranularProperties_H

#include "IOdictionary.H"
#include "autoPtr.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

//- granularProperties registered in obr, else read from constant/ into
//  fromDisk (which then owns it); nullptr if it is neither registered nor
//  on disk
const dictionary* lookupGranularProperties
(
    const objectRegistry& obr,
    autoPtr<IOdictionary>& fromDisk
);

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
