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

#include "PailhaPouliquen.H"
#include "checkedEntries.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace dilatancyModels
{
    defineTypeNameAndDebug(PailhaPouliquen, 0);
    addToRunTimeSelectionTable(dilatancyModel, PailhaPouliquen, dictionary);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::dilatancyModels::PailhaPouliquen::PailhaPouliquen
(
    const dictionary& dict,
    const scalar phib
)
:
    dilatancyModel(typeName, dict, phib),
    K_
    (
        checkedEntries::getOrDefault(coeffs_, "K", dimless, 4,
            {0, 100, true, false}).value()
    ),
    b_
    (
        checkedEntries::getOrDefault(coeffs_, "b", dimless, 0.9,
            {0, 100, false, false}).value()
    ),
    n_
    (
        checkedEntries::getOrDefault(coeffs_, "n", dimless, 1,
            {0.5, 4, false, false}).value()
    ),
    phiMin_
    (
        checkedEntries::getOrDefault(coeffs_, "phiMin", dimless,
            min(0.3, phib), {0, phib, true, false}).value()
    ),
    phiMax_
    (
        checkedEntries::getOrDefault(coeffs_, "phiMax", dimless,
            max(0.64, phib), {phib, 1, false, true}).value()
    ),
    tanPsiMax_
    (
        checkedEntries::getOrDefault(coeffs_, "tanPsiMax", dimless, 0.4,
            {0, 1, true, false}).value()
    )
{
    if (dict.found(typeName + "Coeffs"))
    {
        checkedEntries::checkKeywords(coeffs_, coeffNames());
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::dilatancyModels::PailhaPouliquen::phiEq
(
    const scalar I
) const
{
    // I may be GREAT where p = 0: phib/(1 + b I) -> 0, floored
    const scalar bI = b_*max(I, scalar(0));
    return max(phib_/(1 + (n_ == 1 ? bI : Foam::pow(bI, n_))), phiMin_);
}


Foam::scalar Foam::dilatancyModels::PailhaPouliquen::ISaturation() const
{
    // phib/(1 + (b I)^n) = phiMin
    return b_ > 0 ? Foam::pow(phib_/phiMin_ - 1, 1/n_)/b_ : GREAT;
}


Foam::scalar Foam::dilatancyModels::PailhaPouliquen::tanPsi
(
    const scalar phi,
    const scalar I
) const
{
    return max(-tanPsiMax_, min(K_*(phi - phiEq(I)), tanPsiMax_));
}


Foam::scalar Foam::dilatancyModels::PailhaPouliquen::dTanPsiDphi
(
    const scalar phi,
    const scalar I
) const
{
    // of the unclipped law: the implicit limit stays on where tan(psi) is
    // clipped, so that a large |gammaDot| deltaT cannot overshoot phi_eq
    return K_;
}


Foam::scalar Foam::dilatancyModels::PailhaPouliquen::dTanPsidI
(
    const scalar phi,
    const scalar I
) const
{
    // tan(psi) = K (phi - phi_eq(I)) inside the clip; phi_eq =
    // phib/(1 + (b I)^n) above its floor phiMin
    const scalar Ic = max(I, scalar(0));
    const scalar bI = b_*Ic;
    const scalar bIn = (n_ == 1 ? bI : Foam::pow(bI, n_));
    const scalar phiEqFree = phib_/(1 + bIn);
    const scalar t = K_*(phi - max(phiEqFree, phiMin_));
    if (phiEqFree <= phiMin_ || mag(t) >= tanPsiMax_ || !(Ic > 0))
    {
        return 0;
    }
    // d phi_eq/dI = -phib n b (b I)^(n-1)/(1 + (b I)^n)^2
    const scalar dPhiEqdI = -phib_*n_*bIn/(Ic*sqr(1 + bIn));
    return -K_*dPhiEqdI;
}


void Foam::dilatancyModels::PailhaPouliquen::writeData(Ostream& os) const
{
    os  << "    dilatancy PailhaPouliquen: tan(psi) = K (phi - phi_eq(I)),"
        << " phi_eq = max(phib/(1 + (b I)^n), phiMin)" << nl
        << "    K " << K_ << ", b " << b_;
    if (n_ != 1)
    {
        os  << ", n " << n_ << " (phi_eq = phib/(1 + (b I)^n))";
    }
    os  << ", phiMin " << phiMin_
        << ", phiMax " << phiMax_ << ", tanPsiMax " << tanPsiMax_
        << ", phib " << phib_ << nl;
    if (!localPermeability())
    {
        os  << "    permeability of the bulk packing phib (localPermeability no)"
            << nl;
    }
    else if (permeabilityDilation_ < 1)
    {
        os  << "    permeability of phib - " << permeabilityDilation_
            << " (phib - phi) (permeabilityDilation, a diagnosis)" << nl;
    }
    if (tensionViscosity_ > 0)
    {
        os  << "    grains in tension separate at alpha (-p)/zeta,"
            << " tensionViscosity zeta " << tensionViscosity_ << " Pa s" << nl;
    }
    if (nonlocalLength_ > 0)
    {
        os  << "    I of the rate law filtered over nonlocalLength "
            << nonlocalLength_ << " m" << nl;
    }
}


// ************************************************************************* //
