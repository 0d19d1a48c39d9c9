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

#include "rateDilatancy.H"
#include "mixtureDensity.H"
#include "MULES.H"
#include "upwind.H"
#include "fvm.H"
#include "fvc.H"
#include "fvMatrices.H"
#include "zeroGradientFvPatchFields.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace granularPhaseModels
{
    defineTypeNameAndDebug(rateDilatancy, 0);
    addToRunTimeSelectionTable(granularPhaseModel, rateDilatancy, dictionary);
}
}

const Foam::word
Foam::granularPhaseModels::rateDilatancy::packingSchemeName_
(
    "interpolate(packing)"
);


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::granularPhaseModels::rateDilatancy::correctGasPacking()
{
    scalarField& gp = gasPacking_.primitiveFieldRef();
    forAll(gp, celli)
    {
        gp[celli] = law_->permeabilityPacking(packing_[celli]);
    }
}


Foam::tmp<Foam::volScalarField::Internal>
Foam::granularPhaseModels::rateDilatancy::imposedDilatation() const
{
    if (tensionDilatation_.valid())
    {
        return dilatation_() + tensionDilatation_()();
    }
    return tmp<volScalarField::Internal>(dilatation_());
}


Foam::tmp<Foam::volScalarField>
Foam::granularPhaseModels::rateDilatancy::initialGrainFraction
(
    const volScalarField& alpha,
    const dimensionedScalar& phib
)
{
    // not registered: the model's own field takes it over
    IOobject cHeader
    (
        "grainFraction", alpha.time().timeName(), alpha.mesh(),
        IOobject::MUST_READ, IOobject::NO_WRITE, false
    );
    if (cHeader.typeHeaderOk<volScalarField>(true))
    {
        return tmp<volScalarField>(new volScalarField(cHeader, alpha.mesh()));
    }

    // The boundary types of alpha.grains: where alpha is inletOutlet
    // (inletValue 0: the orifice, an open top) c is too, so that air
    // flowing in carries no grains.  With zeroGradient there, the upwind
    // flux of MULES brought c_P back in with the air, which fed solids into
    // cells without grains and, once c_P < 0, drove c further negative
    // every step
    Info<< "    no grainFraction in " << alpha.time().timeName()
        << ": c = alpha.grains phib, with the boundary types of "
        << alpha.name() << nl;
    cHeader.readOpt() = IOobject::NO_READ;
    tmp<volScalarField> tc
    (
        new volScalarField(cHeader, alpha*phib, alpha.boundaryField().types())
    );
    tc.ref().correctBoundaryConditions();
    return tc;
}


Foam::tmp<Foam::scalarField>
Foam::granularPhaseModels::rateDilatancy::lagWeight
(
    const volScalarField& gammaDot,
    const scalar deltaT
) const
{
    return tmp<scalarField>::New
    (
        mesh_.nCells(), deltaT/(deltaT + law_->relaxationTime())
    );
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::granularPhaseModels::rateDilatancy::rateDilatancy
(
    const volScalarField& alpha,
    const surfaceScalarField& phi,
    const granularViscosityModel& rheology,
    const dictionary& dict,
    const dimensionedScalar& phib,
    const dimensionedScalar& rhoF
)
:
    granularPhaseModel(alpha, phi, rheology, dict, phib, rhoF),
    packingSchemeGiven_
    (
        mesh_.schemesDict().subDict("interpolationSchemes").found
        (
            packingSchemeName_
        )
    ),
    c_
    (
        IOobject("grainFraction", mesh_.time().timeName(), mesh_,
            IOobject::NO_READ, IOobject::AUTO_WRITE),
        initialGrainFraction(alpha, phib)
    ),
    packing_
    (
        IOobject("packing", mesh_.time().timeName(), mesh_,
            IOobject::NO_READ, IOobject::AUTO_WRITE),
        mesh_,
        phib,
        zeroGradientFvPatchScalarField::typeName
    ),
    gasPacking_
    (
        IOobject("gasPacking", mesh_.time().timeName(), mesh_,
            IOobject::NO_READ, IOobject::NO_WRITE),
        mesh_,
        phib,
        zeroGradientFvPatchScalarField::typeName
    ),
    dilatation_
    (
        IOobject("dilatation", mesh_.time().timeName(), mesh_,
            IOobject::READ_IF_PRESENT, IOobject::AUTO_WRITE),
        mesh_,
        dimensionedScalar(dimless/dimTime, Zero),
        zeroGradientFvPatchScalarField::typeName
    ),
    grainPhi0_
    (
        IOobject("grainPhi0", mesh_.time().timeName(), mesh_,
            IOobject::NO_READ, IOobject::NO_WRITE),
        mesh_,
        dimensionedScalar(phi.dimensions(), Zero)
    )
{
    if (!law_->active())
    {
        FatalIOErrorInFunction(dict)
            << "granularPhaseModel " << type() << " with dilatancyModel "
            << law_->type() << " in " << dict.name() << ": a dilatant"
            << " phase needs a dilatancy law (e.g. dilatancyModel"
            << " PailhaPouliquen)" << exit(FatalIOError);
    }

    // The packing on the faces of the solid flux (the cell's c/alpha):
    // upwind (first order) unless system/fvSchemes names a scheme for it
    Info<< "    packing on the faces: "
        << (
               packingSchemeGiven_
             ? word
               (
                   mesh_.interpolationScheme(packingSchemeName_)[0]
                  .wordToken()
               )
             : word("upwind")
           )
        << " (interpolationSchemes " << packingSchemeName_ << ")" << nl;

    const dictionary& alphaControls = mesh_.solverDict(alpha.name());
    const label nAlphaSubCycles
    (
        alphaControls.getOrDefault<label>("nAlphaSubCycles", 1)
    );
    if (nAlphaSubCycles != 1)
    {
        FatalIOErrorInFunction(alphaControls)
            << "nAlphaSubCycles " << nAlphaSubCycles << " in "
            << alphaControls.name() << " (system/fvSolution): with"
            << " dilatancyModel " << law_->type() << " in "
            << dict.name() << " the solid fraction is transported"
            << " with the alpha step; valid: nAlphaSubCycles 1"
            << exit(FatalIOError);
    }

    if (!mesh_.solutionDict().subDict("solvers").found("grainFraction"))
    {
        FatalIOErrorInFunction(mesh_.solutionDict())
            << "No solver controls for grainFraction in "
            << mesh_.solutionDict().name() << ": with dilatancyModel "
            << law_->type() << " the solid fraction is transported with"
            << " MULES like alpha.grains; add e.g."
            << " \"(alpha.grains|grainFraction)\" { nAlphaSubCycles 1;"
            << " cAlpha 1; } in solvers" << exit(FatalIOError);
    }

    law_->packing(c_, alpha, packing_);
    correctGasPacking();

    // The mixture holds the grains' own packing from the start, so that
    // the pressure the solver makes from p_rgh (p = p_rgh + rho g.h) is the
    // one the last run ended with, and the hydrostatic start's p_rgh
    // matches it
    rho_ == mixtureDensity::fromSolidFraction(c_, rheology_.rhoP(), rhoF_);
    rho_.oldTime() == rho_;
    grainPhi0_ = phi*fvc::interpolate(alpha)*fvc::interpolate(packing_);
    rhoPhi_ = mixtureDensity::massFlux
    (
        grainPhi0_, phi_, rheology_.rhoP(), rhoF_
    );

    Info<< "    solid mass " << gSum(c_.primitiveField()*mesh_.V().field())
          *rheology_.rhoP().value() << " kg (mesh), mean packing in the"
        << " grains "
        << gSum((packing_*alpha_)().primitiveField()*mesh_.V().field())
          /max(gSum(alpha_.primitiveField()*mesh_.V().field()), VSMALL)
        << nl;

    if (law_->tensionViscosity() > 0)
    {
        tensionDilatation_.reset
        (
            new volScalarField
            (
                IOobject("tensionDilatation", mesh_.time().timeName(), mesh_,
                    IOobject::READ_IF_PRESENT, IOobject::AUTO_WRITE),
                mesh_,
                dimensionedScalar(dimless/dimTime, Zero),
                zeroGradientFvPatchScalarField::typeName
            )
        );
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::tmp<Foam::volScalarField::Internal>
Foam::granularPhaseModels::rateDilatancy::gasSource() const
{
    if (law_->poreGasSource())
    {
        return imposedDilatation();
    }
    return tmp<volScalarField::Internal>();
}


void Foam::granularPhaseModels::rateDilatancy::solveAlpha
(
    volScalarField& alpha,
    surfaceScalarField& alphaPhi
)
{
    // The packing each cell's region volume holds at the start of the
    // step, c/alpha in [0, phiMax]: the face value of the solid flux.  Not
    // the packing field, floored at phiMin for the physics, which in a
    // nearly empty free-surface cell (c/alpha << phiMin) let the region
    // flux carry out more solids than the cell held (zeroGradient: on a
    // boundary face the face value is the patch value, so an outflow face
    // carries its own cell's ratio)
    volScalarField cPerAlpha
    (
        IOobject("cPerAlpha", mesh_.time().timeName(), mesh_),
        c_/max(alpha, dimensionedScalar("alphaSmall", dimless, 1e-12)),
        zeroGradientFvPatchScalarField::typeName
    );
    cPerAlpha.primitiveFieldRef() =
        max(min(cPerAlpha.primitiveField(), law_->phiMax()), 0.0);
    cPerAlpha.correctBoundaryConditions();

    // d(alpha)/dt + div(alpha U) = alpha div(u_p): the granular region
    // grows with its own dilation (source = the mixture divergence)
    const tmp<volScalarField::Internal> tdivUp(imposedDilatation());
    MULES::explicitSolve
    (
        geometricOneField(),
        alpha,
        phi_,
        alphaPhi,
        zeroField(),
        tdivUp(),
        oneField(),
        zeroField()
    );

    // Solid fraction c = alpha phi: d(c)/dt + div(c U) = 0 with the
    // limited region flux times the face packing, itself limited by MULES
    // to keep c in [0, phiMax] (the region grows by its source, the solids
    // do not); conservative, so the solid mass balance is exact to
    // round-off
    grainPhi0_ = alphaPhi*
    (
        packingSchemeGiven_
      ? fvc::interpolate(cPerAlpha, phi_, packingSchemeName_)
      : upwind<scalar>(mesh_, phi_).interpolate(cPerAlpha)
    );
    const scalarField cMax(mesh_.nCells(), law_->phiMax());
    const scalarField cMin(mesh_.nCells(), Zero);
    MULES::explicitSolve
    (
        geometricOneField(),
        c_,
        phi_,
        grainPhi0_,
        zeroField(),
        zeroField(),
        cMax,
        cMin
    );
    law_->packing(c_, alpha, packing_);
    correctGasPacking();
}


void Foam::granularPhaseModels::rateDilatancy::correctDensity
(
    const surfaceScalarField& alphaPhi0
)
{
    rhoPhi_ = mixtureDensity::massFlux
    (
        grainPhi0_, phi_, rheology_.rhoP(), rhoF_
    );
    rho_ == mixtureDensity::fromSolidFraction(c_, rheology_.rhoP(), rhoF_);

    const scalar Vg = gSum(alpha_.primitiveField()*mesh_.V().field());
    Info<< "Packing: mean in the grains "
        << gSum((alpha_*packing_)().primitiveField()*mesh_.V().field())
          /max(Vg, VSMALL)
        << "  min " << gMin(packing_.primitiveField())
        << "  solid mass " << rheology_.rhoP().value()
          *gSum(c_.primitiveField()*mesh_.V().field())
        << " kg (mesh)  grainFraction min "
        << gMin(c_.primitiveField()) << endl;
}


void Foam::granularPhaseModels::rateDilatancy::correct
(
    const volVectorField& U,
    const volScalarField& p
)
{
    // Dilation rate alpha |gammaDot| tan(psi(phi, I)) from the packing
    // after the transport step and the strain rate and pressure of the
    // last iteration, imposed through a first-order lag of time constant
    // tau: the pressure that creates a divergence in one step scales as
    // rho S dx^2/deltaT, so a rate switching from step to step (through
    // p -> I -> phi_eq) feeds back on itself; with tau much shorter than
    // the shear time 1/|gammaDot| the lag leaves the physics, and any
    // steady state, unchanged.  The linearisation in the packing
    // (implicitRate) divides the lag's weight (dilatancyModel::
    // implicitLagWeight), not the target: a steady state is the target
    // rate whatever deltaT
    const scalar deltaT = mesh_.time().deltaTValue();
    const volScalarField gammaDot(granularViscosityModel::shearRate(U));
    const tmp<volScalarField> tI(rheology_.I(gammaDot, p));
    const tmp<volScalarField> tIn(law_->rateLawI(tI()));
    correctRateLaw(gammaDot, tIn());
    const tmp<volScalarField> tS
    (
        law_->dilatationRate(gammaDot, packing_, tIn(), alpha_, deltaT)
    );
    tmp<scalarField> tw(lagWeight(gammaDot, deltaT));
    law_->implicitLagWeight(tw.ref(), gammaDot, packing_, tIn(), deltaT);
    dilatation_.primitiveFieldRef() +=
        tw()*(tS().primitiveField() - dilatation_.primitiveField());
    dilatation_.correctBoundaryConditions();
}


void Foam::granularPhaseModels::rateDilatancy::addTension
(
    fvScalarMatrix& p_rghEqn,
    const volScalarField& p,
    const volScalarField& gh
)
{
    // Grains cannot pull on each other: where the granular region's
    // pressure is negative (at the last solution) they separate at the
    // rate alpha (-p)/zeta, implicit in p = p_rgh + rho gh, so that p -> 0
    // there as zeta -> 0
    if (tensionDilatation_.valid())
    {
        tensionCoeff_ =
            alpha_*neg(p)
           /dimensionedScalar
            (
                "tensionViscosity", dimPressure*dimTime,
                law_->tensionViscosity()
            );
        p_rghEqn -= fvm::Sp(tensionCoeff_(), p_rghEqn.psi());
        p_rghEqn -= tensionCoeff_()*rho_*gh;
    }
}


void Foam::granularPhaseModels::rateDilatancy::correctTension
(
    const volScalarField& p_rgh,
    const volScalarField& gh
)
{
    if (tensionCoeff_.valid())
    {
        // the separation rate this solution imposed (the flux's
        // divergence holds it): the next alpha step's source
        volScalarField& T = tensionDilatation_();
        T = -tensionCoeff_()*(p_rgh + rho_*gh);
        T.correctBoundaryConditions();
        const scalar Vt = gSum
        (
            neg(-T.primitiveField())*mesh_.V().field()
        );
        Info<< "Tension: " << Vt << " m3 (mesh) of grains separating, max "
            << "rate " << gMax(T.primitiveField()) << " 1/s" << endl;
        tensionCoeff_.clear();
    }
}


void Foam::granularPhaseModels::rateDilatancy::pressureSource
(
    fvScalarMatrix& p_rghEqn,
    const volScalarField& p,
    const volScalarField& gh
)
{
    // div(phi) = alpha div(u_p), the dilation of the grains
    p_rghEqn += dilatation_();
    addTension(p_rghEqn, p, gh);
}


void Foam::granularPhaseModels::rateDilatancy::pressureSolved
(
    const volScalarField& p_rgh,
    const volScalarField& gh
)
{
    correctTension(p_rgh, gh);
}


void Foam::granularPhaseModels::rateDilatancy::continuityErrors
(
    const surfaceScalarField& phi,
    scalar& cumulativeContErr
) const
{
    // Continuity error against the imposed dilation
    const volScalarField::Internal contErr
    (
        fvc::div(phi)().internalField() - imposedDilatation()()
    );
    const scalar deltaT = mesh_.time().deltaTValue();
    const scalar sumLocalContErr =
        deltaT*mag(contErr)().weightedAverage(mesh_.V()).value();
    const scalar globalContErr =
        deltaT*contErr.weightedAverage(mesh_.V()).value();
    cumulativeContErr += globalContErr;
    Info<< "time step continuity errors (against the dilation) : sum local"
        << " = " << sumLocalContErr << ", global = " << globalContErr
        << ", cumulative = " << cumulativeContErr << endl;
}


Foam::wordList
Foam::granularPhaseModels::rateDilatancy::solverNames() const
{
    // the dilatancy's filtered I, if used
    return wordList({"Inonlocal"});
}


// ************************************************************************* //
