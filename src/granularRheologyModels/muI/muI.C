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

#include "muI.H"
#include "checkedEntries.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace granularViscosityModels
{
    defineTypeNameAndDebug(muI, 0);
    addToRunTimeSelectionTable(granularViscosityModel, muI, dictionary);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::granularViscosityModels::muI::muI(const dictionary& dict)
:
    granularViscosityModel(dict),
    muS_
    (
        checkedEntries::get(coeffs_, "muS", dimless,
            checkedEntries::positive())
    ),
    deltaMu_
    (
        checkedEntries::get(coeffs_, "deltaMu", dimless,
            checkedEntries::nonNegative())
    ),
    I0_
    (
        checkedEntries::get(coeffs_, "I0", dimless,
            checkedEntries::positive())
    )
{
    setWellPosednessLaw(muS_.value(), deltaMu_.value(), I0_.value());
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::granularViscosityModels::muI::writeData(Ostream& os) const
{
    os  << "    law    " << type() << nl
        << "    muS " << muS_.value() << ", deltaMu " << deltaMu_.value()
        << ", I0 " << I0_.value() << nl;
    const Pair<scalar> w(wellPosedWindow());
    if (w.first() > 0 && w.second() > 0)
    {
        os  << "    plain mu(I) well posed for " << w.first() << " < I < "
            << w.second() << " (Barker et al. 2015)" << nl;
    }
    else
    {
        os  << "    plain mu(I) ill-posed for all I (Barker et al. 2015)"
            << nl;
    }
    granularViscosityModel::writeData(os);
}


// ************************************************************************* //
