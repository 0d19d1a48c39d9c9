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

#include "BarkerGray.H"
#include "checkedEntries.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace granularViscosityModels
{
    defineTypeNameAndDebug(BarkerGray, 0);
    addToRunTimeSelectionTable(granularViscosityModel, BarkerGray, dictionary);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::granularViscosityModels::BarkerGray::BarkerGray(const dictionary& dict)
:
    muI(dict),
    IN_(wellPosedWindow().first()),
    A_(0),
    alpha_(0)
{
    if (coeffs_.found("IN"))
    {
        IN_ = checkedEntries::get(coeffs_, "IN", dimless,
            checkedEntries::positive()).value();
    }
    if (IN_ <= 0)
    {
        FatalIOErrorInFunction(coeffs_)
            << "The plain mu(I) law with muS " << muS() << ", deltaMu "
            << deltaMu() << ", I0 " << I0() << " has no well-posed window;"
            << " give 'IN' explicitly in " << coeffs_.name()
            << exit(FatalIOError);
    }

    // C1 matching at IN: mu = sqrt(alpha/ln(A/I)) has I mu'/mu = 1/(2 ln(A/I))
    const scalar muN = muPlain(IN_);
    const scalar dmuN = deltaMu()*I0()/sqr(I0() + IN_);
    const scalar nuN = IN_*dmuN/muN;
    A_ = IN_*exp(0.5/nuN);
    alpha_ = sqr(muN)*0.5/nuN;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::granularViscosityModels::BarkerGray::mu
(
    const scalar I
) const
{
    if (I >= IN_)
    {
        return muPlain(I);
    }
    if (I <= 0)
    {
        return 0;
    }
    return sqrt(alpha_/log(A_/I));
}


void Foam::granularViscosityModels::BarkerGray::writeData(Ostream& os) const
{
    muI::writeData(os);
    os  << "    IN " << IN_ << ", A " << A_ << ", alpha " << alpha_ << nl;
}


// ************************************************************************* //
