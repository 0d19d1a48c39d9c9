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

#include "massBalance.H"

#include <sstream>

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::massBalance::massBalance()
:
    M0_(-1),
    discharged_(0),
    totalOut_(0),
    remaining_(0),
    balanceError_(0)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::massBalance::readState
(
    const functionObjects::stateFunctionObject& fo
)
{
    M0_ = fo.getProperty<scalar>("M0", -1);
    discharged_ = fo.getProperty<scalar>("discharged", 0);
    totalOut_ = fo.getProperty<scalar>("totalOut", 0);

    // The state at 17 significant digits, whatever the case's
    // writePrecision (the scalar entries above are rounded to it)
    if (fo.foundProperty("exactState"))
    {
        std::istringstream iss(fo.getProperty<string>("exactState", string()));
        double M0 = 0, md = 0, mo = 0;
        if (iss >> M0 >> md >> mo)
        {
            M0_ = M0;
            discharged_ = md;
            totalOut_ = mo;
        }
    }
}


void Foam::massBalance::writeState
(
    functionObjects::stateFunctionObject& fo
) const
{
    fo.setProperty("M0", M0_);
    fo.setProperty("discharged", discharged_);
    fo.setProperty("totalOut", totalOut_);

    std::ostringstream oss;
    oss.precision(17);
    oss << M0_ << ' ' << discharged_ << ' ' << totalOut_;
    fo.setProperty("exactState", string(oss.str()));
}


void Foam::massBalance::add
(
    const scalar Qi,
    const scalar QAll,
    const scalar deltaT,
    const scalar remaining
)
{
    discharged_ += Qi*deltaT;
    totalOut_ += QAll*deltaT;

    remaining_ = remaining;
    balanceError_ = (remaining_ + totalOut_ - M0_)/max(M0_, VSMALL);
}


// ************************************************************************* //
