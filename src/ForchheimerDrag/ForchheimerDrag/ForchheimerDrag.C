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

#include "ForchheimerDrag.H"
#include "checkedEntries.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::ForchheimerDrag::ForchheimerDrag
(
    const dictionary& dict,
    const dimensionedScalar& d
)
:
    rhoF_(checkedEntries::get(dict, "rhoF", dimDensity,
        checkedEntries::positive())),
    etaF_(checkedEntries::get(dict, "etaF", dimDynamicViscosity,
        checkedEntries::positive())),
    d_("d", dimLength, d.value()),
    permeability_(permeabilityModel::New(dict))
{
    if (d_.dimensions() != d.dimensions())
    {
        FatalErrorInFunction
            << "Grain diameter with dimensions " << d.dimensions()
            << abort(FatalError);
    }
    if (!(d_.value() > 0))
    {
        FatalIOErrorInFunction(dict)
            << "Grain diameter d = " << d_.value() << " must be > 0"
            << exit(FatalIOError);
    }
}


Foam::ForchheimerDrag::ForchheimerDrag(const dictionary& dict)
:
    ForchheimerDrag
    (
        dict,
        checkedEntries::get(dict, "d", dimLength, checkedEntries::positive())
    )
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::ForchheimerDrag::a(const scalar phi) const
{
    return etaF_.value()/permeability_->kappaV(phi, d_.value());
}


Foam::scalar Foam::ForchheimerDrag::b(const scalar phi) const
{
    return rhoF_.value()*d_.value()*permeability_->invKappaI(phi, d_.value());
}


Foam::scalar Foam::ForchheimerDrag::pressureGradient
(
    const scalar magW,
    const scalar phi
) const
{
    return (a(phi) + b(phi)*mag(magW))*magW;
}


Foam::vector Foam::ForchheimerDrag::pressureGradient
(
    const vector& w,
    const scalar phi
) const
{
    return (a(phi) + b(phi)*mag(w))*w;
}


Foam::scalar Foam::ForchheimerDrag::mobility
(
    const scalar magGradP,
    const scalar phi
) const
{
    return mobility(a(phi), b(phi), mag(magGradP));
}


Foam::scalar Foam::ForchheimerDrag::Rep(const scalar magW) const
{
    return rhoF_.value()*mag(magW)*d_.value()/etaF_.value();
}


Foam::scalar Foam::ForchheimerDrag::ForchheimerRatio
(
    const scalar magW,
    const scalar phi
) const
{
    return b(phi)*mag(magW)/a(phi);
}


void Foam::ForchheimerDrag::writeData(Ostream& os) const
{
    os  << "    gas rhoF " << rhoF_.value() << " kg/m3, etaF "
        << etaF_.value() << " Pa s; grains d " << d_.value() << " m;"
        << " permeability " << permeability_->type();
    permeability_->writeCoeffs(os);
    os  << (darcyOnly() ? " (Darcy only)" : " (Darcy-Forchheimer)") << nl;
}


// ************************************************************************* //
