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

#include "Ergun.H"
#include "checkedEntries.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace permeabilityModels
{
    defineTypeNameAndDebug(Ergun, 0);
    addToRunTimeSelectionTable(permeabilityModel, Ergun, dictionary);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::permeabilityModels::Ergun::Ergun(const dictionary& dict)
:
    permeabilityModel(dict),
    A_(checkedEntries::getOrDefault(coeffs_, "A", dimless, 150,
        checkedEntries::positive()).value()),
    B_(checkedEntries::getOrDefault(coeffs_, "B", dimless, 1.75,
        checkedEntries::nonNegative()).value())
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::permeabilityModels::Ergun::kappaV
(
    const scalar phi,
    const scalar d
) const
{
    checkPhi(phi, "Ergun");
    return pow3(1 - phi)*sqr(d)/(A_*sqr(phi));
}


Foam::scalar Foam::permeabilityModels::Ergun::invKappaI
(
    const scalar phi,
    const scalar d
) const
{
    checkPhi(phi, "Ergun");
    return B_*phi/(pow3(1 - phi)*sqr(d));
}


// ************************************************************************* //
