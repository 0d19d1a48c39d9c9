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

#include "frictionalDilatancy.H"
#include "checkedEntries.H"
#include "fvm.H"
#include "fvMatrices.H"
#include "zeroGradientFvPatchFields.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace granularPhaseModels
{
    defineTypeNameAndDebug(frictionalDilatancy, 0);
    addToRunTimeSelectionTable
    (
        granularPhaseModel,
        frictionalDilatancy,
        dictionary
    );
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::granularPhaseModels::frictionalDilatancy::frictionalDilatancy
(
    const volScalarField& alpha,
    const surfaceScalarField& phi,
    const granularViscosityModel& rheology,
    const dictionary& dict,
    const dimensionedScalar& phib,
    const dimensionedScalar& rhoF
)
:
    rateDilatancy(alpha, phi, rheology, dict, phib, rhoF),
    coeffs_(checkedEntries::coeffsDict(dict, typeName + "Coeffs")),
    relaxationStrain_
    (
        checkedEntries::getOrDefault(coeffs_, "relaxationStrain", dimless,
            0, checkedEntries::nonNegative()).value()
    ),
    frictionCoupling_(coeffs_.getOrDefault<bool>("frictionCoupling", true)),
    tanPsi_
    (
        IOobject("tanPsi", alpha.time().timeName(), alpha.mesh(),
            IOobject::READ_IF_PRESENT, IOobject::AUTO_WRITE),
        alpha.mesh(),
        dimensionedScalar(dimless, Zero),
        zeroGradientFvPatchScalarField::typeName
    ),
    S0_
    (
        IOobject("dilatationExplicit", alpha.time().timeName(), alpha.mesh(),
            IOobject::NO_READ, IOobject::NO_WRITE),
        alpha.mesh(),
        dimensionedScalar(dimless/dimTime, Zero)
    ),
    Sp_
    (
        IOobject("dilatationSensitivity", alpha.time().timeName(),
            alpha.mesh(), IOobject::NO_READ, IOobject::NO_WRITE),
        alpha.mesh(),
        dimensionedScalar(dimless/dimTime/dimPressure, Zero)
    ),
    p0_
    (
        IOobject("dilatationPressure", alpha.time().timeName(), alpha.mesh(),
            IOobject::NO_READ, IOobject::NO_WRITE),
        alpha.mesh(),
        dimensionedScalar(dimPressure, Zero)
    )
{
    if (dict.isDict(typeName + "Coeffs"))
    {
        checkedEntries::checkKeywords
        (
            coeffs_, wordList({"relaxationStrain", "frictionCoupling"})
        );
    }
    const word lawCoeffs(law_->type() + "Coeffs");
    if
    (
        dict.isDict(lawCoeffs)
     && dict.subDict(lawCoeffs).found("dilatationRelaxationTime")
    )
    {
        FatalIOErrorInFunction(dict.subDict(lawCoeffs))
            << "Entry 'dilatationRelaxationTime' in "
            << dict.subDict(lawCoeffs).name() << ": granularPhaseModel "
            << typeName << " lags the imposed dilation in strain, with"
            << " 'relaxationStrain' in " << dict.name() << '/' << typeName
            << "Coeffs; remove dilatationRelaxationTime"
            << exit(FatalIOError);
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::tmp<Foam::scalarField>
Foam::granularPhaseModels::frictionalDilatancy::lagWeight
(
    const volScalarField& gammaDot,
    const scalar deltaT
) const
{
    tmp<scalarField> tw(new scalarField(mesh_.nCells(), 1));
    if (relaxationStrain_ > 0)
    {
        scalarField& w = tw.ref();
        forAll(w, celli)
        {
            const scalar strain = mag(gammaDot[celli])*deltaT;
            w[celli] = strain/(strain + relaxationStrain_);
        }
    }
    return tw;
}


void Foam::granularPhaseModels::frictionalDilatancy::correctRateLaw
(
    const volScalarField& gammaDot,
    const volScalarField& I
)
{
    scalarField& t = tanPsi_.primitiveFieldRef();
    forAll(t, celli)
    {
        t[celli] = law_->tanPsi(packing_[celli], I[celli]);
    }
    tanPsi_.correctBoundaryConditions();
}


void Foam::granularPhaseModels::frictionalDilatancy::correct
(
    const volVectorField& U,
    const volScalarField& p
)
{
    const scalar deltaT = mesh_.time().deltaTValue();
    const volScalarField gammaDot(granularViscosityModel::shearRate(U));
    const tmp<volScalarField> tI(rheology_.I(gammaDot, p));
    const tmp<volScalarField> tIn(law_->rateLawI(tI()));
    const volScalarField& In = tIn();
    correctRateLaw(gammaDot, In);
    const tmp<volScalarField> tS
    (
        law_->dilatationRate(gammaDot, packing_, In, alpha_, deltaT)
    );
    tmp<scalarField> tw(lagWeight(gammaDot, deltaT));
    law_->implicitLagWeight(tw.ref(), gammaDot, packing_, In, deltaT);
    const scalarField& w = tw();
    forAll(S0_, celli)
    {
        const scalar a = min(max(alpha_[celli], scalar(0)), scalar(1));
        S0_[celli] =
            dilatation_[celli]
          + w[celli]*(tS()[celli] - dilatation_[celli]);
        Sp_[celli] =
            w[celli]*a*law_->dDilatationRatedp
            (
                gammaDot[celli], packing_[celli], In[celli], p[celli],
                deltaT
            );
        p0_[celli] = p[celli];
    }
    dilatation_.primitiveFieldRef() = S0_.field();
    dilatation_.correctBoundaryConditions();
}


void Foam::granularPhaseModels::frictionalDilatancy::pressureSource
(
    fvScalarMatrix& p_rghEqn,
    const volScalarField& p,
    const volScalarField& gh
)
{
    // S(p) = S0 + dS/dp (p_rgh + rho gh - p0): the rate law's response to
    // the pressure that imposing it creates is taken implicitly (dS/dp
    // <= 0 adds to the diagonal of the Laplacian), instead of lagging the
    // imposed divergence behind it
    p_rghEqn += (S0_ + Sp_*(rho_()*gh() - p0_))();
    p_rghEqn += fvm::Sp(Sp_, p_rghEqn.psi());
    addTension(p_rghEqn, p, gh);
}


void Foam::granularPhaseModels::frictionalDilatancy::pressureSolved
(
    const volScalarField& p_rgh,
    const volScalarField& gh
)
{
    dilatation_.primitiveFieldRef() =
        (S0_ + Sp_*(p_rgh() + rho_()*gh() - p0_))().field();
    dilatation_.correctBoundaryConditions();
    correctTension(p_rgh, gh);
}


Foam::tmp<Foam::volScalarField>
Foam::granularPhaseModels::frictionalDilatancy::eta
(
    const volScalarField& gammaDot,
    const volScalarField& p
) const
{
    if (frictionCoupling_)
    {
        return rheology_.eta(gammaDot, p, tanPsi_);
    }
    return rheology_.eta(gammaDot, p);
}


Foam::wordList
Foam::granularPhaseModels::frictionalDilatancy::keywords() const
{
    wordList k(rateDilatancy::keywords());
    k.append(typeName + "Coeffs");
    return k;
}


void Foam::granularPhaseModels::frictionalDilatancy::writeData
(
    Ostream& os
) const
{
    os  << "    granular phase " << type() << ": the rate law's divergence"
        << " implicit in the pressure";
    if (relaxationStrain_ > 0)
    {
        os  << ", lagged over a strain of " << relaxationStrain_
            << " (relaxationStrain)";
    }
    os  << (frictionCoupling_ ? "; tan(psi) added to mu(I)" : "; mu(I) alone")
        << " (frictionCoupling)" << nl;
}


// ************************************************************************* //
