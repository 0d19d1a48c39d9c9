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

#include "constant.H"
#include "checkedEntries.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace permeabilityModels
{
    defineTypeNameAndDebug(constant, 0);
    addToRunTimeSelectionTable(permeabilityModel, constant, dictionary);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::permeabilityModels::constant::constant(const dictionary& dict)
:
    permeabilityModel(dict),
    kappaV_(checkedEntries::get(coeffs_, "kappaV", dimArea,
        checkedEntries::positive()).value()),
    invKappaI_(0)
{
    if (coeffs_.found("kappaI"))
    {
        invKappaI_ = 1/checkedEntries::get(coeffs_, "kappaI", dimArea,
            checkedEntries::positive()).value();
    }
}


// ************************************************************************* //
