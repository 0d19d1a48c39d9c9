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

#include "dilatancyModel.H"
#include "fvm.H"
#include "fvMatrices.H"
#include "zeroGradientFvPatchFields.H"
#include "checkedEntries.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(dilatancyModel, 0);
    defineRunTimeSelectionTable(dilatancyModel, dictionary);
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::dilatancyModel::dilatancyModel
(
    const word& type,
    const dictionary& dict,
    const scalar phib
)
:
    coeffs_(checkedEntries::coeffsDict(dict, type + "Coeffs")),
    phib_(phib),
    relaxationTime_(0),
    poreGasSource_(true),
    implicitRate_(true),
    implicitTarget_(false),
    permeabilityDilation_(1),
    nonlocalLength_(0),
    tensionViscosity_(0)
{
    // optionalSubDict returns the top level without the sub-dictionary;
    // the coefficients then come from their defaults
    if (!dict.found(type + "Coeffs"))
    {
        coeffs_ = dictionary(dict, dictionary());
        coeffs_.name() = dict.name() + '/' + type + "Coeffs";
    }
    relaxationTime_ = checkedEntries::getOrDefault(coeffs_,
        "dilatationRelaxationTime", dimTime, 3e-3,
        checkedEntries::nonNegative()).value();
    poreGasSource_ = coeffs_.getOrDefault<bool>("poreGasSource", true);
    implicitRate_ = coeffs_.getOrDefault<bool>("implicitRate", true);
    {
        const word form
        (
            coeffs_.getOrDefault<word>("implicitRateForm", "lag")
        );
        if (form != "lag" && form != "target")
        {
            FatalIOErrorInFunction(coeffs_)
                << "Entry 'implicitRateForm' = " << form << " in dictionary "
                << coeffs_.name() << " is not a valid choice: valid choices"
                << " are 2(lag target)" << exit(FatalIOError);
        }
        implicitTarget_ = (form == "target");
    }
    permeabilityDilation_ = checkedEntries::getOrDefault(coeffs_,
        "permeabilityDilation", dimless, 1,
        checkedEntries::range{0, 1, false, false}).value();
    // localPermeability no: the gas sees none of the dilation (w = 0)
    if (!coeffs_.getOrDefault<bool>("localPermeability", true))
    {
        if (coeffs_.found("permeabilityDilation"))
        {
            FatalIOErrorInFunction(coeffs_)
                << "'localPermeability no' and 'permeabilityDilation' in "
                << coeffs_.name() << " both set the packing the gas sees"
                << " ('localPermeability no' is 'permeabilityDilation 0'):"
                << " give one of them" << exit(FatalIOError);
        }
        permeabilityDilation_ = 0;
    }
    nonlocalLength_ = checkedEntries::getOrDefault(coeffs_,
        "nonlocalLength", dimLength, 0,
        checkedEntries::nonNegative()).value();
    tensionViscosity_ = checkedEntries::getOrDefault(coeffs_,
        "tensionViscosity", dimPressure*dimTime, 0,
        checkedEntries::nonNegative()).value();

}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::dilatancyModel::permeabilityPacking(const scalar phi) const
{
    return phib_ - permeabilityDilation_*(phib_ - phi);
}


Foam::scalar Foam::dilatancyModel::packing
(
    const scalar c,
    const scalar alpha,
    const scalar alphaMin
) const
{
    if (alpha < alphaMin)
    {
        return phib_;
    }
    return min(max(c/alpha, phiMin()), phiMax());
}


void Foam::dilatancyModel::packing
(
    const volScalarField& c,
    const volScalarField& alpha,
    volScalarField& phi
) const
{
    scalarField& pi = phi.primitiveFieldRef();
    forAll(pi, celli)
    {
        pi[celli] = packing(c[celli], alpha[celli]);
    }
    phi.correctBoundaryConditions();
}


Foam::tmp<Foam::volScalarField> Foam::dilatancyModel::phiEq
(
    const volScalarField& I
) const
{
    tmp<volScalarField> tphi
    (
        new volScalarField
        (
            IOobject("phiEq", I.time().timeName(), I.mesh()),
            I.mesh(),
            dimensionedScalar("phib", dimless, phib_)
        )
    );
    scalarField& pi = tphi.ref().primitiveFieldRef();
    forAll(pi, celli)
    {
        pi[celli] = phiEq(I[celli]);
    }
    return tphi;
}


Foam::tmp<Foam::volScalarField> Foam::dilatancyModel::rateLawI
(
    const volScalarField& I
) const
{
    if (nonlocalLength_ <= 0)
    {
        // the local I itself, not a copy
        return tmp<volScalarField>(I);
    }

    // phi_eq is flat beyond ISaturation: clipping there leaves the local
    // law unchanged and keeps I = GREAT (p = 0) out of the filter
    const scalar Isat = ISaturation();
    tmp<volScalarField> tIl
    (
        new volScalarField
        (
            IOobject("Inonlocal", I.time().timeName(), I.mesh()),
            I.mesh(),
            dimensionedScalar(dimless, Zero),
            zeroGradientFvPatchScalarField::typeName
        )
    );
    volScalarField& Il = tIl.ref();
    volScalarField Ic("Iclipped", Il);
    Ic.primitiveFieldRef() = min(max(I.primitiveField(), scalar(0)), Isat);
    Ic.correctBoundaryConditions();

    fvScalarMatrix IlEqn
    (
        fvm::Sp(dimensionedScalar("one", dimless, 1.0), Il)
      - fvm::laplacian
        (
            dimensionedScalar("l2", sqr(dimLength), sqr(nonlocalLength_)),
            Il
        )
     ==
        Ic
    );
    IlEqn.solve(I.mesh().solverDict("Inonlocal"));
    Il.primitiveFieldRef() = min(max(Il.primitiveField(), scalar(0)), Isat);
    Il.correctBoundaryConditions();
    return tIl;
}


Foam::scalar Foam::dilatancyModel::dilatationRate
(
    const scalar gammaDot,
    const scalar phi,
    const scalar I,
    const scalar deltaT
) const
{
    // (the target form's expression as it was, bit for bit)
    const scalar g = mag(gammaDot);
    const scalar dt = implicitRate_ && implicitTarget_ ? deltaT : 0;
    return g*tanPsi(phi, I)
       /(1 + dt*g*phi*max(dTanPsiDphi(phi, I), scalar(0)));
}


Foam::scalar Foam::dilatancyModel::rateStiffness
(
    const scalar gammaDot,
    const scalar phi,
    const scalar I
) const
{
    if (!implicitRate_)
    {
        return 0;
    }
    return mag(gammaDot)*phi*max(dTanPsiDphi(phi, I), scalar(0));
}


Foam::scalar Foam::dilatancyModel::implicitLagWeight
(
    const scalar w,
    const scalar gammaDot,
    const scalar phi,
    const scalar I,
    const scalar deltaT
) const
{
    if (!implicitRate_ || implicitTarget_)
    {
        return w;
    }
    return w/(1 + w*deltaT*rateStiffness(gammaDot, phi, I));
}


void Foam::dilatancyModel::implicitLagWeight
(
    scalarField& w,
    const volScalarField& gammaDot,
    const volScalarField& phi,
    const volScalarField& I,
    const scalar deltaT
) const
{
    forAll(w, celli)
    {
        w[celli] = implicitLagWeight
        (
            w[celli], gammaDot[celli], phi[celli], I[celli], deltaT
        );
    }
}


Foam::scalar Foam::dilatancyModel::dDilatationRatedp
(
    const scalar gammaDot,
    const scalar phi,
    const scalar I,
    const scalar p,
    const scalar deltaT
) const
{
    if (!(p > 0) || !(I < GREAT))
    {
        return 0;
    }
    const scalar g = mag(gammaDot);
    const scalar dt = implicitRate_ && implicitTarget_ ? deltaT : 0;
    return g*dTanPsidI(phi, I)*(-I/(2*p))
       /(1 + dt*g*phi*max(dTanPsiDphi(phi, I), scalar(0)));
}


Foam::tmp<Foam::volScalarField> Foam::dilatancyModel::dilatationRate
(
    const volScalarField& gammaDot,
    const volScalarField& phi,
    const volScalarField& I,
    const volScalarField& alpha,
    const scalar deltaT
) const
{
    if (gammaDot.dimensions() != dimless/dimTime)
    {
        FatalErrorInFunction
            << "Expected a strain rate [1/s], got " << gammaDot.dimensions()
            << abort(FatalError);
    }

    tmp<volScalarField> trate
    (
        new volScalarField
        (
            IOobject("dilatation", gammaDot.time().timeName(), gammaDot.mesh()),
            gammaDot.mesh(),
            dimensionedScalar(dimless/dimTime, Zero)
        )
    );
    scalarField& ri = trate.ref().primitiveFieldRef();
    forAll(ri, celli)
    {
        const scalar a = min(max(alpha[celli], scalar(0)), scalar(1));
        ri[celli] =
            a*dilatationRate(gammaDot[celli], phi[celli], I[celli], deltaT);
    }
    return trate;
}


// ************************************************************************* //
