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

Application
    Test-granularPhaseModel

Description
    Unit tests of libgranularPhaseModels without the solver, in case
    directories written under /tmp (system/fvSchemes, system/fvSolution,
    0/grainFraction for a restart): a column of 6 cells of 1 cm
    (tests/unit/include/testMesh.H boxMesh) with alpha 1, 1, 0.75, 0.5,
    0.25, 0, and a closed 10 x 10 box.  Grains rhoP 2500 kg/m3,
    d = 538 um, phib 0.6, air rhoF 1.2 kg/m3; PailhaPouliquen K 4, b 0.7,
    tau 3 ms, time step 1 ms:

    - selection: granularPhaseModel, by default incompressible with
      dilatancyModel none or absent and rateDilatancy with another law;
      refusals naming the file and the choices (incompressible with
      PailhaPouliquen, rateDilatancy with none, an unknown name,
      nAlphaSubCycles 2 with rateDilatancy, no grainFraction controls);
    - incompressible: rho = alpha phib rhoP + (1 - alpha) rhoF (1e-14),
      rhoPhi = interpolate(rho) phi at construction, and after
      correctDensity(alphaPhi) rhoPhi = alphaPhi (rho_g - rho_f) + phi rho_f;
      solveAlpha with a central (unbounded) flux of a sharp blob in a
      rotating flow: alpha stays in [0, 1] and its volume is conserved
      (the same step without the limiter leaves [0, 1]);
    - rateDilatancy: c = alpha phib at the start, rho = c (rhoP - rhoF) +
      rhoF, i.e. the incompressible rho plus the pore gas of the grains
      alpha (1 - phib) rhoF; a restart's grainFraction is read; the gas
      sees permeabilityPacking(phi) (nullptr with localPermeability no);
      gasSource empty with poreGasSource no;
    - correct(U, p) on the simple shear U = (gammaDot z, 0, 0): the lagged
      rate w alpha |gd| tanPsi/(1 + dt |gd| phi K), w = dt/(dt + tau), at
      hand values (1e-12), and (1 - (1 - w)^2) of it after two steps; a
      loose packing compacts (tanPsi < 0);
    - pressureSource: -V S into the matrix source and nothing else; with
      tensionViscosity zeta, -V alpha/zeta on the diagonal where p < 0 and
      V (alpha/zeta) rho gh in the source; pressureSolved gives the
      separation rate -(alpha/zeta)(p_rgh + rho gh);
    - solveAlpha with no flux: alpha grows by dt S, c stays, the packing
      is c/(alpha + dt S); in the closed box with the rotating flow the
      solid and the region volumes are conserved to round-off, c stays in
      [0, phiMax], rho and rhoPhi follow c and the solid flux, and the
      solid flux is the limited region flux times the upwind cell's c/alpha
      (alpha to 1e-12 of [0, 1] with nLimiterIter 10);
    - continuityErrors: the cumulative error grows by dt (<div phi> - <S>)
      with the volume averages, and by dt <div phi> for incompressible.

\*---------------------------------------------------------------------------*/

#include "unitTest.H"
#include "testMesh.H"
#include "testCase.H"
#include "granularPhaseModel.H"
#include "incompressible.H"
#include "rateDilatancy.H"
#include "frictionalDilatancy.H"
#include "granularViscosityModel.H"
#include "fvc.H"
#include "fvMatrices.H"
#include "surfaceFields.H"
#include "zeroGradientFvPatchFields.H"
#include "fixedValueFvPatchFields.H"

using namespace Foam;
using namespace unitTest;

namespace
{

const scalar rhoP = 2500, d = 538e-6, phib = 0.6, rhoF = 1.2;
const scalar Kpp = 4, bpp = 0.7, tau = 3e-3, dt = 1e-3;
const scalar alphaCol[6] = {1, 1, 0.75, 0.5, 0.25, 0};

std::string granularBody(const std::string& extra = "")
{
    return "granularViscosityModel muI; d 538e-6; rhoP 2500; etaMax 50;"
        " etaMin 1e-3; muICoeffs { muS 0.4; deltaMu 0.28; I0 0.4; }"
        " phib 0.6; " + extra;
}

// implicitRateForm target (the scheme before, whose hand values the
// checks below hold) unless form says lag (the default of the law)
std::string lawBody
(
    const std::string& extra = "",
    const std::string& form = "target"
)
{
    return "dilatancyModel PailhaPouliquen; PailhaPouliquenCoeffs { K 4;"
        " b 0.7; dilatationRelaxationTime 3e-3; implicitRateForm " + form
      + "; " + extra + " }";
}

// nLimiterIter 10: the MULES limiter converged (the default 3 left alpha
// at -4.5e-6 and 1 + 1.0e-6 in the rotating blob below)
const std::string goodSolvers
(
    "    \"(alpha.grains|grainFraction)\""
    " { nAlphaSubCycles 1; cAlpha 1; nLimiterIter 10; }"
);

tmp<volScalarField> field
(
    const fvMesh& mesh,
    const word& name,
    const dimensionSet& dims,
    const scalar value = 0
)
{
    return tmp<volScalarField>::New
    (
        IOobject(name, mesh.time().timeName(), mesh,
            IOobject::NO_READ, IOobject::NO_WRITE),
        mesh,
        dimensionedScalar(name, dims, value),
        zeroGradientFvPatchScalarField::typeName
    );
}

tmp<surfaceScalarField> faceFlux(const fvMesh& mesh, const word& name)
{
    return tmp<surfaceScalarField>::New
    (
        IOobject(name, mesh.time().timeName(), mesh,
            IOobject::NO_READ, IOobject::NO_WRITE),
        mesh,
        dimensionedScalar(name, dimVolume/dimTime, 0)
    );
}

// The case: a Time, its mesh, the rheology
struct testCase
{
    scratchCase scratch;
    fileName dir;
    autoPtr<Time> runTime;
    autoPtr<fvMesh> mesh;
    autoPtr<granularViscosityModel> rheology;

    testCase
    (
        const word& name,
        const std::string& solvers,
        const label nx,
        const label nz,
        const vector& L
    )
    :
        scratch(name),
        dir(scratch.dir())
    {
        writeSystemFiles(dir, solvers);
        runTime.reset(testTime(dir.name()).ptr());
        runTime->setDeltaT(dt);
        mesh.reset
        (
            boxMesh(runTime(), nx, 1, nz, L, IOobject::READ_IF_PRESENT).ptr()
        );
        const dictionary rd(stringDict(granularBody(), granularFile()));
        rheology.reset(granularViscosityModel::New(rd).ptr());
    }

    fileName granularFile() const
    {
        return dir/"constant"/"granularProperties";
    }

    dictionary dict(const std::string& extra) const
    {
        return stringDict(granularBody(extra), granularFile());
    }

    autoPtr<granularPhaseModel> New
    (
        const volScalarField& alpha,
        const surfaceScalarField& phi,
        const dictionary& dict
    ) const
    {
        return granularPhaseModel::New
        (
            alpha, phi, rheology(), dict,
            dimensionedScalar("phib", dimless, phib),
            dimensionedScalar("rhoF", dimDensity, rhoF)
        );
    }
};

const granularPhaseModels::rateDilatancy& rate(const granularPhaseModel& m)
{
    return refCast<const granularPhaseModels::rateDilatancy>(m);
}

// The lagged rate's target by hand: alpha |gd| tanPsi/(1 + dt |gd| phi K)
scalar rateByHand
(
    const scalar alpha,
    const scalar gd,
    const scalar phi,
    const scalar p
)
{
    const scalar I = gd*d/std::sqrt(p/rhoP);
    const scalar phiEq = phib/(1 + bpp*I);
    const scalar tanPsi = max(min(Kpp*(phi - phiEq), 0.4), -0.4);
    return alpha*gd*tanPsi/(1 + dt*gd*phi*Kpp);
}

// Volume average of a field of cell values
scalar average(const fvMesh& mesh, const scalarField& f)
{
    return gSum(f*mesh.V().field())/gSum(mesh.V().field());
}

scalar maxRelDiff(const scalarField& a, const scalarField& b)
{
    return gMax(mag(a - b))/max(gMax(mag(b)), VSMALL);
}

// A simple shear U = (gd z, 0, 0), exact on the column's walls as well
// (grad U, hence gammaDot = gd, exact)
tmp<volVectorField> simpleShear(const fvMesh& mesh, const scalar gd)
{
    tmp<volVectorField> tU
    (
        new volVectorField
        (
            IOobject("U", mesh.time().timeName(), mesh),
            mesh,
            dimensionedVector("U", dimVelocity, Zero),
            fixedValueFvPatchVectorField::typeName
        )
    );
    volVectorField& U = tU.ref();
    const scalarField z(mesh.C().primitiveField().component(vector::Z));
    forAll(U, i) { U[i] = vector(gd*z[i], 0, 0); }
    const vectorField& Cf = mesh.Cf().boundaryField()[0];
    U.boundaryFieldRef()[0] == gd*Cf.component(vector::Z)*vector(1, 0, 0);
    return tU;
}

} // End anonymous namespace


void run();

int main()
{
    return runChecks(run);
}


void run()
{
    // Column of 6 cells, dz = 1 cm, 1 cm x 1 cm
    const scalar H = 0.06, W = 0.01;
    testCase col("gdfUnitTestGranularPhase", goodSolvers, 1, 6,
        vector(W, W, H));
    const fvMesh& mesh = col.mesh();
    Time& runTime = col.runTime();
    const scalarField z(mesh.C().primitiveField().component(vector::Z));
    const scalarField& V = mesh.V().field();
    const std::string file(col.granularFile());

    volScalarField alpha(field(mesh, "alpha.grains", dimless));
    forAll(alpha, i) { alpha[i] = alphaCol[i]; }
    alpha.correctBoundaryConditions();
    const scalarField alpha0(alpha.primitiveField());
    surfaceScalarField phi(faceFlux(mesh, "phi"));

    // --- Selection -----------------------------------------------------------
    {
        const dictionary dict(col.dict(""));
        autoPtr<granularPhaseModel> m(col.New(alpha, phi, dict));
        check("no dilatancyModel: incompressible with the law none",
            m->type() == "incompressible" && m->law().type() == "none"
         && !m->law().active(), m->type());
        check("incompressible: no packing field, the gas sees phib, no "
            "gas source", !m->packing() && !m->gasPacking()
         && !m->gasSource().valid(), "has them");
        check("incompressible: keywords granularPhaseModel, dilatancyModel",
            m->keywords() == wordList({"granularPhaseModel", "dilatancyModel"})
         && m->solverNames().empty(), "wrong keywords");
        close("incompressible: rho_g = phib rhoP", m->rhoG().value(), 1500,
            1e-15);
    }
    {
        const dictionary dict(col.dict("dilatancyModel none;"));
        check("dilatancyModel none: incompressible",
            col.New(alpha, phi, dict)->type() == "incompressible", "other");
    }
    {
        const dictionary dict
        (
            col.dict("granularPhaseModel incompressible; dilatancyModel none;")
        );
        check("granularPhaseModel incompressible selects it",
            col.New(alpha, phi, dict)->type() == "incompressible", "other");
    }
    {
        const dictionary dict(col.dict(lawBody()));
        autoPtr<granularPhaseModel> m(col.New(alpha, phi, dict));
        check("dilatancyModel PailhaPouliquen: rateDilatancy by default",
            m->type() == "rateDilatancy" && m->law().active()
         && m->law().type() == "PailhaPouliquen", m->type());
        check("rateDilatancy: reads PailhaPouliquenCoeffs, solves Inonlocal",
            m->keywords() == wordList({"granularPhaseModel", "dilatancyModel",
                "PailhaPouliquenCoeffs"})
         && m->solverNames() == wordList({"Inonlocal"}), "wrong keywords");
    }
    {
        const dictionary dict
        (
            col.dict("granularPhaseModel rateDilatancy; " + lawBody())
        );
        check("granularPhaseModel rateDilatancy selects it",
            col.New(alpha, phi, dict)->type() == "rateDilatancy", "other");
    }

    // --- Refusals ------------------------------------------------------------
    expectFatal("incompressible with PailhaPouliquen is refused",
        [&](){ col.New(alpha, phi, col.dict("granularPhaseModel"
            " incompressible; " + lawBody())); },
        {"incompressible", "PailhaPouliquen", "dilatancyModel none", file});
    expectFatal("rateDilatancy with dilatancyModel none is refused",
        [&](){ col.New(alpha, phi, col.dict("granularPhaseModel"
            " rateDilatancy; dilatancyModel none;")); },
        {"rateDilatancy", "none", "dilatancy law", file});
    expectFatal("rateDilatancy without a dilatancyModel is refused",
        [&](){ col.New(alpha, phi, col.dict("granularPhaseModel"
            " rateDilatancy;")); },
        {"rateDilatancy", "none", "dilatancy law", file});
    expectFatal("an unknown granularPhaseModel lists the valid ones",
        [&](){ col.New(alpha, phi, col.dict("granularPhaseModel dilatant;"
            " " + lawBody())); },
        {"Unknown granularPhaseModel type dilatant", "incompressible",
         "rateDilatancy", file});
    expectFatal("an unknown dilatancyModel lists the valid ones",
        [&](){ col.New(alpha, phi, col.dict("dilatancyModel Roux;")); },
        {"Roux", "PailhaPouliquen", "none", file});
    {
        testCase sub("gdfUnitTestGranularPhaseSubCycle",
            "    \"(alpha.grains|grainFraction)\" { nAlphaSubCycles 2; }",
            1, 2, vector(W, W, 0.02));
        volScalarField a(field(sub.mesh(), "alpha.grains", dimless, 1));
        surfaceScalarField f(faceFlux(sub.mesh(), "phi"));
        const std::string fvSolution(sub.dir/"system"/"fvSolution");
        expectFatal("rateDilatancy with nAlphaSubCycles 2 is refused",
            [&](){ sub.New(a, f, sub.dict(lawBody())); },
            {"nAlphaSubCycles 2", "valid: nAlphaSubCycles 1", fvSolution});
        check("incompressible sub-cycles (nAlphaSubCycles 2 accepted)",
            sub.New(a, f, sub.dict(""))->type() == "incompressible",
            "refused");
    }
    {
        testCase noC("gdfUnitTestGranularPhaseNoC",
            "    alpha.grains { nAlphaSubCycles 1; cAlpha 1; }",
            1, 2, vector(W, W, 0.02));
        volScalarField a(field(noC.mesh(), "alpha.grains", dimless, 1));
        surfaceScalarField f(faceFlux(noC.mesh(), "phi"));
        const std::string fvSolution(noC.dir/"system"/"fvSolution");
        expectFatal("rateDilatancy without grainFraction controls is refused",
            [&](){ noC.New(a, f, noC.dict(lawBody())); },
            {"No solver controls for grainFraction", fvSolution,
             "(alpha.grains|grainFraction)"});
    }

    // --- incompressible: rho and rhoPhi at hand values ---------------------
    {
        // phi 2e-7 m3/s up through every horizontal internal face
        forAll(phi, facei)
        {
            phi[facei] = mesh.Sf()[facei].z() > 0 ? 2e-7 : 0;
        }
        const dictionary dict(col.dict(""));
        autoPtr<granularPhaseModel> m(col.New(alpha, phi, dict));
        const volScalarField& rho = m->rho();
        scalarField rhoHand(6);
        forAll(rhoHand, i)
        {
            rhoHand[i] = alphaCol[i]*phib*rhoP + (1 - alphaCol[i])*rhoF;
        }
        close("incompressible: rho = alpha phib rhoP + (1 - alpha) rhoF",
            maxRelDiff(rho.primitiveField(), rhoHand), 0, 1e-14);
        close("incompressible: rho at alpha 0.75 by hand (1125.3 kg/m3)",
            rho[2], 0.75*1500 + 0.25*1.2, 1e-14);
        check("incompressible: rho in kg/m3, rhoPhi in kg/s",
            rho.dimensions() == dimDensity
         && m->rhoPhi().dimensions() == dimMass/dimTime, "wrong dimensions");
        // internal face 2 (between cells 2 and 3) at construction:
        // linear interpolate(rho) phi
        label f23 = -1;
        forAll(phi, facei)
        {
            if
            (
                mesh.owner()[facei] == 2 && mesh.neighbour()[facei] == 3
            )
            {
                f23 = facei;
            }
        }
        close("incompressible: rhoPhi = interpolate(rho) phi at the start",
            m->rhoPhi()[f23], 0.5*(rhoHand[2] + rhoHand[3])*2e-7, 1e-14);

        nextTimeIndex(runTime);
        surfaceScalarField alphaPhi("alphaPhi", phi*fvc::interpolate(alpha));
        m->solveAlpha(alpha, alphaPhi);
        m->correctDensity(alphaPhi);
        scalar errPhi = 0, errRho = 0;
        forAll(phi, facei)
        {
            errPhi = max(errPhi, mag(m->rhoPhi()[facei]
              - (alphaPhi[facei]*(1500 - rhoF) + phi[facei]*rhoF)));
        }
        forAll(alpha, i)
        {
            errRho = max(errRho, mag(rho[i]
              - (alpha[i]*1500 + (1 - alpha[i])*rhoF)));
        }
        close("incompressible: rhoPhi = alphaPhi (rho_g - rho_f) + phi rho_f "
            "after correctDensity (over 1500 phi)", errPhi/(1500*2e-7), 0,
            1e-14);
        close("incompressible: rho follows the new alpha (over 1500)",
            errRho/1500, 0, 1e-14);
        check("incompressible: the column's alpha moved up", alpha[5] > 0,
            "alpha top " + std::to_string(alpha[5]));
        alpha.primitiveFieldRef() = alpha0;
        alpha.correctBoundaryConditions();
        phi = dimensionedScalar("0", phi.dimensions(), 0);
    }

    // --- rateDilatancy at the start -----------------------------------------
    const dimensionedScalar phibD("phib", dimless, phib);
    {
        const dictionary dict(col.dict(lawBody()));
        autoPtr<granularPhaseModel> m(col.New(alpha, phi, dict));
        const volScalarField& c = rate(m()).grainFraction();
        scalarField rhoHand(6), cHand(6), rhoTwo(6);
        forAll(cHand, i)
        {
            cHand[i] = alphaCol[i]*phib;
            rhoHand[i] = cHand[i]*(rhoP - rhoF) + rhoF;
            rhoTwo[i] = alphaCol[i]*phib*rhoP + (1 - alphaCol[i])*rhoF;
        }
        close("rateDilatancy: c = alpha phib at the start",
            maxRelDiff(c.primitiveField(), cHand), 0, 1e-15);
        close("rateDilatancy: rho = c (rhoP - rhoF) + rhoF",
            maxRelDiff(m->rho().primitiveField(), rhoHand), 0, 1e-14);
        close("rateDilatancy: rho at alpha 0.5 by hand (0.3 x 2498.8 + 1.2)",
            m->rho()[3], 0.3*2498.8 + 1.2, 1e-14);
        close("rateDilatancy: rho = the two-region rho + the pore gas of the "
            "grains alpha (1 - phib) rhoF (cell 0)",
            m->rho()[0] - rhoTwo[0], (1 - phib)*rhoF, 1e-12);
        scalar errPacking = 0;
        forAll(alpha, i)
        {
            errPacking = max(errPacking, mag((*m->packing())[i] - phib));
        }
        close("rateDilatancy: packing phib everywhere at the start "
            "(phib in the air)", errPacking, 0, 1e-15);
        check("rateDilatancy: the gas sees the packing, and the dilation "
            "(poreGasSource yes)", m->gasPacking() && m->gasSource().valid(),
            "nullptr or no source");
        check("rateDilatancy: the dilation starts at 0",
            gMax(mag(rate(m()).dilatation().primitiveField())) == 0,
            "non-zero");
        check("rateDilatancy: c and the dilation rate have their dimensions",
            c.dimensions() == dimless
         && rate(m()).dilatation().dimensions() == dimless/dimTime,
            "wrong dimensions");
        check("rateDilatancy: c takes alpha's boundary types",
            c.boundaryField()[0].type() == alpha.boundaryField()[0].type(),
            c.boundaryField()[0].type());

        // The granular viscosity is the rheology's
        volScalarField gd(field(mesh, "gd", dimless/dimTime, 20));
        volScalarField p(field(mesh, "pEta", dimPressure, 800));
        close("granular phase: eta = the rheology's eta(gammaDot, p)",
            m->eta(gd, p)()[1], col.rheology->eta(20, 800), 1e-15);
    }
    {
        // A restart: 0/grainFraction holds packing 0.5 in the grains
        writeFile(col.dir, "0/grainFraction", "volScalarField",
            "dimensions [0 0 0 0 0 0 0];\n"
            "internalField nonuniform List<scalar> 6(0.5 0.5 0.375 0.25"
            " 0.125 0);\n"
            "boundaryField { walls { type zeroGradient; } }\n");
        const dictionary dict(col.dict(lawBody("permeabilityDilation 0.6;")));
        autoPtr<granularPhaseModel> m(col.New(alpha, phi, dict));
        close("restart: grainFraction read (cell 2: 0.375)",
            rate(m()).grainFraction()[2], 0.375, 1e-15);
        close("restart: packing c/alpha = 0.5", (*m->packing())[3], 0.5,
            1e-15);
        close("restart: the gas sees permeabilityPacking(0.5) = "
            "phib - 0.6 (phib - 0.5) = 0.54", (*m->gasPacking())[1], 0.54,
            1e-14);
        close("restart: gasPacking is the law's permeabilityPacking",
            (*m->gasPacking())[4],
            m->law().permeabilityPacking((*m->packing())[4]), 1e-15);
        close("restart: rho = 0.5 rhoP + 0.5 rhoF in a full cell",
            m->rho()[0], 0.5*rhoP + 0.5*rhoF, 1e-14);

        // Simple shear at a loose packing: it compacts (tanPsi < 0)
        const scalar gd = 50;
        tmp<volVectorField> tU(simpleShear(mesh, gd));
        const volVectorField& U = tU();
        volScalarField p(field(mesh, "p", dimPressure, 1000));
        m->correct(U, p);
        const scalar w = dt/(dt + tau);
        close("restart: loose grains (0.5 < phi_eq) compact at the lagged "
            "rate", rate(m()).dilatation()[0],
            w*rateByHand(1, gd, 0.5, 1000), 1e-12);
        check("restart: the compaction rate is negative",
            rate(m()).dilatation()[0] < 0,
            std::to_string(rate(m()).dilatation()[0]));
        Foam::rm(col.dir/"0"/"grainFraction");
    }
    {
        const dictionary dict(col.dict(lawBody("localPermeability no;")));
        check("localPermeability no: the gas sees phib (no gasPacking)",
            !col.New(alpha, phi, dict)->gasPacking(), "gasPacking");
    }
    {
        const dictionary dict(col.dict(lawBody("poreGasSource no;")));
        check("poreGasSource no: no gas source",
            !col.New(alpha, phi, dict)->gasSource().valid(), "source");
    }

    // --- rateDilatancy: the dilation of a simple shear ----------------------
    {
        const dictionary dict(col.dict(lawBody()));
        autoPtr<granularPhaseModel> m(col.New(alpha, phi, dict));

        // U = (gd z, 0, 0), exact on the walls: grad(U) exact, gammaDot = gd
        const scalar gd = 50;
        tmp<volVectorField> tU(simpleShear(mesh, gd));
        const volVectorField& U = tU();
        close("shear: gammaDot = sqrt(2) |symm(grad U)| = gd",
            granularViscosityModel::shearRate(U)()[2], gd, 1e-13);

        // p 500, 700, ... 1500 Pa: I from 0.0269/sqrt(p/2500)
        volScalarField p(field(mesh, "p", dimPressure));
        forAll(p, i) { p[i] = 500 + 200*i; }
        p.correctBoundaryConditions();

        const scalar w = dt/(dt + tau);
        m->correct(U, p);
        const volScalarField& S = rate(m()).dilatation();
        scalarField Shand(6);
        forAll(Shand, i)
        {
            Shand[i] = rateByHand(alphaCol[i], gd, phib, p[i]);
        }
        close("shear: dilation = w alpha gd tanPsi/(1 + dt gd phi K) in every "
            "cell", maxRelDiff(S.primitiveField(), w*Shand), 0, 1e-12);
        {
            // cell 0 by hand: I = 50 x 538e-6/sqrt(500/2500)
            const scalar I = 50*538e-6/std::sqrt(0.2);
            const scalar tp = 4*(0.6 - 0.6/(1 + 0.7*I));
            close("shear: cell 0 by hand, 0.25 x 50 tanPsi/1.12",
                S[0], 0.25*50*tp/1.12, 1e-12);
        }
        check("shear: dense grains dilate, none in the air",
            S[0] > 0 && S[5] == 0, "S0 " + std::to_string(S[0]));
        close("shear: alpha 0.5 halves the rate of a full cell at the same "
            "I (by hand)", S[3]/(w*rateByHand(1, gd, phib, p[3])), 0.5,
            1e-12);
        m->correct(U, p);
        close("shear: after two steps (1 - (1 - w)^2) = 0.4375 of the rate",
            maxRelDiff(S.primitiveField(), 0.4375*Shand), 0, 1e-12);

        // implicitRateForm lag (the law's default): the linearisation in
        // the packing divides the lag's weight, w' = w/(1 + w dt k), k =
        // gd phi K, and the target is the explicit rate alpha gd tanPsi,
        // so that the steady state is the target whatever dt (the target
        // form's steady state is the target over 1 + dt k = 1.12)
        {
            const dictionary dictL(col.dict(lawBody("", "lag")));
            autoPtr<granularPhaseModel> mL(col.New(alpha, phi, dictL));
            const scalar k = gd*phib*Kpp;
            const scalar wL = w/(1 + w*dt*k);
            scalarField Se(6);
            forAll(Se, i)
            {
                Se[i] = rateByHand(alphaCol[i], gd, phib, p[i])*(1 + dt*k);
            }
            mL->correct(U, p);
            const volScalarField& SL = rate(mL()).dilatation();
            close("shear, lag: dilation = w/(1 + w dt k) alpha gd tanPsi in "
                "every cell", maxRelDiff(SL.primitiveField(), wL*Se), 0,
                1e-12);
            close("shear, lag: cell 0 by hand, 0.25/1.03 x 50 tanPsi",
                SL[0], 0.25/1.03*Shand[0]*1.12, 1e-12);
            mL->correct(U, p);
            close("shear, lag: after two steps (1 - (1 - w')^2) of the "
                "target", maxRelDiff(SL.primitiveField(),
                (1 - sqr(1 - wL))*Se), 0, 1e-12);
            for (label n = 0; n < 2000; ++n) { mL->correct(U, p); m->correct(U, p); }
            close("shear, lag: the steady state is the target alpha gd "
                "tanPsi (2000 steps)", maxRelDiff(SL.primitiveField(), Se),
                0, 1e-10);
            close("shear, target: its steady state is the target over "
                "1 + dt k = 1.12 (2000 steps)",
                maxRelDiff(S.primitiveField(), Shand), 0, 1e-10);
        }
        const tmp<volScalarField::Internal> tGas(m->gasSource());
        close("shear: the gas source is the dilation",
            maxRelDiff(tGas().field(), S.primitiveField()), 0, 0);

        // pressureSource: -V S into the source of the p_rgh matrix
        volScalarField p_rgh(field(mesh, "p_rgh", dimPressure));
        volScalarField gh(field(mesh, "gh", sqr(dimVelocity)));
        forAll(gh, i) { gh[i] = -9.81*z[i]; }
        fvScalarMatrix pEqn(p_rgh, dimVolume/dimTime);
        m->pressureSource(pEqn, p, gh);
        close("pressureSource: matrix source = -V S",
            maxRelDiff(pEqn.source(), -V*S.primitiveField()), 0, 1e-15);
        check("pressureSource: no diagonal without tensionViscosity",
            gMax(mag(pEqn.diag())) == 0, "diagonal");

        // continuityErrors: no flux, then div(phi) = D uniform
        scalar cum = 0.1;
        m->continuityErrors(phi, cum);
        const scalar Smean = average(mesh, S.primitiveField());
        close("continuityErrors: phi = 0 adds -dt <S>", cum - 0.1,
            -dt*Smean, 1e-12);
        surfaceScalarField phiD(faceFlux(mesh, "phiD"));
        const scalar D = Smean;
        forAll(phiD, facei)
        {
            phiD[facei] = D*mesh.Cf()[facei].z()*mesh.Sf()[facei].z();
        }
        forAll(phiD.boundaryField(), patchi)
        {
            phiD.boundaryFieldRef()[patchi] =
                D*mesh.Cf().boundaryField()[patchi].component(vector::Z)
               *mesh.Sf().boundaryField()[patchi].component(vector::Z);
        }
        close("continuityErrors: the flux div(phi) = D by construction",
            fvc::div(phiD)()[4], D, 1e-12);
        cum = 0;
        m->continuityErrors(phiD, cum);
        close("continuityErrors: div(phi) = <S> adds 0 (over dt <S>)",
            cum/(dt*Smean), 0, 1e-12);

        // solveAlpha with no flux: alpha grows by dt S, c stays, the
        // packing is c/(alpha + dt S)
        nextTimeIndex(runTime);
        surfaceScalarField alphaPhi(faceFlux(mesh, "alphaPhi"));
        const scalarField cOld(rate(m()).grainFraction().primitiveField());
        m->solveAlpha(alpha, alphaPhi);
        m->correctDensity(alphaPhi);
        close("solveAlpha: alpha + dt S without flux (the region grows "
            "with its dilation)", maxRelDiff(alpha.primitiveField(),
            alpha0 + dt*S.primitiveField()), 0, 1e-15);
        close("solveAlpha: c unchanged without flux",
            maxRelDiff(rate(m()).grainFraction().primitiveField(), cOld), 0,
            1e-15);
        close("solveAlpha: the packing c/(alpha + dt S) (cell 2)",
            (*m->packing())[2], 0.75*phib/(0.75 + dt*S[2]), 1e-14);
        close("correctDensity: rho stays c (rhoP - rhoF) + rhoF",
            m->rho()[2], 0.75*phib*(rhoP - rhoF) + rhoF, 1e-14);
        alpha.primitiveFieldRef() = alpha0;
        alpha.correctBoundaryConditions();
    }
    {
        // incompressible: the continuity error is div(phi)
        const dictionary dict(col.dict(""));
        autoPtr<granularPhaseModel> m(col.New(alpha, phi, dict));
        surfaceScalarField phiD(faceFlux(mesh, "phiD"));
        const scalar D = 0.3;
        forAll(phiD, facei)
        {
            phiD[facei] = D*mesh.Cf()[facei].z()*mesh.Sf()[facei].z();
        }
        forAll(phiD.boundaryField(), patchi)
        {
            phiD.boundaryFieldRef()[patchi] =
                D*mesh.Cf().boundaryField()[patchi].component(vector::Z)
               *mesh.Sf().boundaryField()[patchi].component(vector::Z);
        }
        scalar cum = 0.1;
        m->continuityErrors(phiD, cum);
        close("incompressible: continuityErrors adds dt <div phi>", cum - 0.1,
            dt*D, 1e-12);
    }

    // --- frictionalDilatancy: the rate implicit in p, and the friction ----
    {
        const std::string law
        (
            "granularPhaseModel frictionalDilatancy; dilatancyModel"
            " PailhaPouliquen; PailhaPouliquenCoeffs { K 4; b 0.7; }"
        );
        autoPtr<granularPhaseModel> m(col.New(alpha, phi, col.dict(law)));
        check("frictionalDilatancy selected",
            m->type() == "frictionalDilatancy", m->type());

        const scalar gd = 50;
        tmp<volVectorField> tU(simpleShear(mesh, gd));
        const volVectorField& U = tU();
        volScalarField p(field(mesh, "p", dimPressure));
        forAll(p, i) { p[i] = 500 + 200*i; }
        p.correctBoundaryConditions();

        m->correct(U, p);
        const volScalarField& S = rate(m()).dilatation();
        scalarField Shand(6), dSdp(6);
        forAll(Shand, i)
        {
            Shand[i] = rateByHand(alphaCol[i], gd, phib, p[i]);
            // central difference of the law's rate in p
            const scalar e = 1e-6*p[i];
            dSdp[i] =
                (
                    rateByHand(alphaCol[i], gd, phib, p[i] + e)
                  - rateByHand(alphaCol[i], gd, phib, p[i] - e)
                )/(2*e);
        }
        close("frictional: no lag, the law's rate alpha gd tanPsi/(1 + dt gd"
            " phi K) in every cell", maxRelDiff(S.primitiveField(), Shand),
            0, 1e-12);

        // the p_rgh matrix: dS/dp on the diagonal (x V), S0 + dS/dp (rho gh
        // - p0) in the source (x -V)
        volScalarField p_rgh(field(mesh, "p_rgh", dimPressure));
        volScalarField gh(field(mesh, "gh", sqr(dimVelocity)));
        forAll(gh, i) { gh[i] = -9.81*z[i]; }
        fvScalarMatrix pEqn(p_rgh, dimVolume/dimTime);
        m->pressureSource(pEqn, p, gh);
        const scalarField diagOverV(pEqn.diag()/V);
        close("frictional: the diagonal is dS/dp, against a central"
            " difference of the law (cells 0-4)",
            maxRelDiff
            (
                scalarField(SubList<scalar>(diagOverV, 5)),
                scalarField(SubList<scalar>(dSdp, 5))
            ), 0, 1e-6);
        check("frictional: dS/dp <= 0 (adds to the Laplacian's diagonal)",
            gMax(diagOverV) <= 0, "max " + std::to_string(gMax(diagOverV)));
        const scalarField& rhoC = m->rho().primitiveField();
        close("frictional: the source -V (S0 + dS/dp (rho gh - p0))",
            maxRelDiff
            (
                pEqn.source(),
                -V*(Shand + diagOverV*(rhoC*gh.primitiveField()
                  - p.primitiveField()))
            ), 0, 1e-12);

        // the solution at p0 + 10 Pa imposes S0 + 10 dS/dp
        forAll(p_rgh, i) { p_rgh[i] = p[i] + 10 - rhoC[i]*gh[i]; }
        p_rgh.correctBoundaryConditions();
        m->pressureSolved(p_rgh, gh);
        close("frictional: after the solve the divergence is S0 + dS/dp dp",
            maxRelDiff(S.primitiveField(), Shand + 10*diagOverV), 0, 1e-12);

        // mu(I) + tan(psi): eta = (mu + tanPsi) p/gd in a full cell
        volScalarField gdF(field(mesh, "gammaDot", dimless/dimTime, gd));
        const tmp<volScalarField> tEta(m->eta(gdF, p));
        {
            const scalar I = gd*d/std::sqrt(p[1]/rhoP);
            const scalar mu = 0.4 + 0.28/(0.4/I + 1);
            const scalar tp =
                max(min(Kpp*(phib - phib/(1 + bpp*I)), 0.4), -0.4);
            close("frictional: eta = (mu(I) + tanPsi) p/gd (cell 1, by hand)",
                tEta()[1], (mu + tp)*p[1]/gd, 1e-12);
            close("frictional: tanPsi field = K (phi - phi_eq) (cell 1)",
                refCast<const granularPhaseModels::frictionalDilatancy>(m())
               .tanPsi()[1], tp, 1e-12);
        }
        autoPtr<granularPhaseModel> mNo
        (
            col.New(alpha, phi, col.dict(law +
                " frictionalDilatancyCoeffs { frictionCoupling no; }"))
        );
        mNo->correct(U, p);
        close("frictional: frictionCoupling no leaves the rheology's eta",
            maxRelDiff(mNo->eta(gdF, p)().primitiveField(),
                col.rheology().eta(gdF, p)().primitiveField()), 0, 0);

        expectFatal("frictional refuses the law's dilatationRelaxationTime",
            [&](){ col.New(alpha, phi, col.dict(
                "granularPhaseModel frictionalDilatancy; " + lawBody())); },
            {"dilatationRelaxationTime", "relaxationStrain"});
        expectFatal("frictional: a negative relaxationStrain",
            [&](){ col.New(alpha, phi, col.dict(law +
                " frictionalDilatancyCoeffs { relaxationStrain -1; }")); },
            {"relaxationStrain", "[0, inf)"});
        expectFatal("frictional: a misspelt coefficient",
            [&](){ col.New(alpha, phi, col.dict(law +
                " frictionalDilatancyCoeffs { frictionCoupeling no; }")); },
            {"frictionCoupeling", "frictionCoupling"});
    }

    // --- Grains in tension (tensionViscosity zeta) --------------------------
    {
        const scalar zeta = 0.1;
        const dictionary dict(col.dict(lawBody("tensionViscosity 0.1;")));
        autoPtr<granularPhaseModel> m(col.New(alpha, phi, dict));
        volScalarField p(field(mesh, "p", dimPressure));
        const scalar pv[6] = {500, -200, 900, -50, 1100, -300};
        forAll(p, i) { p[i] = pv[i]; }
        volScalarField p_rgh(field(mesh, "p_rgh", dimPressure));
        volScalarField gh(field(mesh, "gh", sqr(dimVelocity)));
        forAll(gh, i) { gh[i] = -9.81*z[i]; }
        fvScalarMatrix pEqn(p_rgh, dimVolume/dimTime);
        m->pressureSource(pEqn, p, gh);
        scalarField coeff(6), diagHand(6), sourceHand(6);
        forAll(coeff, i)
        {
            coeff[i] = pv[i] < 0 ? alphaCol[i]/zeta : 0;
            diagHand[i] = -V[i]*coeff[i];
            sourceHand[i] = V[i]*coeff[i]*m->rho()[i]*gh[i];
        }
        close("tension: diagonal -V alpha/zeta where p < 0, 0 elsewhere",
            maxRelDiff(pEqn.diag(), diagHand), 0, 1e-15);
        close("tension: source V (alpha/zeta) rho gh where p < 0",
            maxRelDiff(pEqn.source(), sourceHand), 0, 1e-14);
        check("tension: none in the air (alpha 0, p < 0)",
            pEqn.diag()[5] == 0, std::to_string(pEqn.diag()[5]));

        // the solution's separation rate -(alpha/zeta)(p_rgh + rho gh)
        forAll(p_rgh, i) { p_rgh[i] = 100 - 300*i; }
        m->pressureSolved(p_rgh, gh);
        const volScalarField& T =
            mesh.lookupObject<volScalarField>("tensionDilatation");
        scalarField Thand(6);
        forAll(Thand, i)
        {
            Thand[i] = -coeff[i]*(p_rgh[i] + m->rho()[i]*gh[i]);
        }
        close("tension: pressureSolved gives -(alpha/zeta)(p_rgh + rho gh)",
            maxRelDiff(T.primitiveField(), Thand), 0, 1e-14);
        check("tension: grains in tension separate (rate > 0 in cell 1)",
            T[1] > 0, std::to_string(T[1]));
        close("tension: the gas source holds the separation rate",
            maxRelDiff(m->gasSource()().field(), Thand), 0, 1e-15);
        p_rgh == dimensionedScalar("0", dimPressure, 0);
        m->pressureSolved(p_rgh, gh);
        close("tension: a second pressureSolved without pressureSource "
            "keeps the rate", maxRelDiff(T.primitiveField(), Thand), 0, 0);
    }

    // --- Closed box, rotating flow: bounded and conservative ---------------
    {
        const label n = 10;
        const scalar L = 0.1;
        testCase box("gdfUnitTestGranularPhaseBox", goodSolvers, n, n,
            vector(L, W, L));
        const fvMesh& bm = box.mesh();
        Time& bt = box.runTime();
        const scalarField& Vb = bm.V().field();

        // Stream function psi = psi0 sin(pi x/L) sin(pi z/L), u = dpsi/dz,
        // w = -dpsi/dx: the face fluxes are differences of psi at the
        // face's ends, so that every cell's divergence is 0 to round-off;
        // |u| <= 4 m/s, Courant <= 0.4
        const scalar psi0 = 4*L/constant::mathematical::pi;
        const scalar h = L/n;
        auto psi = [&](const scalar x, const scalar zz)
        {
            return psi0*std::sin(constant::mathematical::pi*x/L)
               *std::sin(constant::mathematical::pi*zz/L);
        };
        surfaceScalarField phiB(faceFlux(bm, "phi"));
        forAll(phiB, facei)
        {
            const vector& Sf = bm.Sf()[facei];
            const point& c = bm.Cf()[facei];
            if (mag(Sf.x()) > 0.5*mag(Sf))
            {
                phiB[facei] = sign(Sf.x())*W
                   *(psi(c.x(), c.z() + h/2) - psi(c.x(), c.z() - h/2));
            }
            else if (mag(Sf.z()) > 0.5*mag(Sf))
            {
                phiB[facei] = -sign(Sf.z())*W
                   *(psi(c.x() + h/2, c.z()) - psi(c.x() - h/2, c.z()));
            }
        }
        close("box: the rotating flux is divergence-free (max |div phi| "
            "dt)", gMax(mag(fvc::div(phiB)().primitiveField()))*dt, 0,
            1e-13);

        auto blob = [&](volScalarField& a)
        {
            forAll(a, i)
            {
                const point& c = bm.C()[i];
                a[i] = (c.x() < 0.05 && c.z() < 0.05) ? 1
                     : ((c.x() < 0.06 && c.z() < 0.05) ? 0.5 : 0);
            }
            a.correctBoundaryConditions();
        };

        for (const word model : {"incompressible", "rateDilatancy"})
        {
            volScalarField a(field(bm, "alpha.grains", dimless));
            blob(a);
            const dictionary dict
            (
                box.dict(model == "rateDilatancy" ? lawBody() : "")
            );
            autoPtr<granularPhaseModel> m(box.New(a, phiB, dict));
            const scalar Va0 = gSum(a.primitiveField()*Vb);

            // the central flux leaves [0, 1] without the limiter
            {
                const surfaceScalarField aPhi(phiB*fvc::interpolate(a));
                const scalarField unlimited
                (
                    a.primitiveField()
                  - dt*fvc::surfaceIntegrate(aPhi)().primitiveField()
                );
                check(model + ": the central flux unlimited leaves [0, 1] "
                    "(min " + Foam::name(gMin(unlimited)) + ")",
                    gMin(unlimited) < -0.05 || gMax(unlimited) > 1.05,
                    "bounded anyway");
            }
            const scalarField aStart(a.primitiveField());
            const scalar Vc0 =
                model == "rateDilatancy"
              ? gSum(rate(m()).grainFraction().primitiveField()*Vb)
              : 0;
            scalar aMin = GREAT, aMax = -GREAT, cMin = GREAT, cMax = -GREAT;
            scalar errRhoPhi = 0, errRho = 0;
            for (label step = 0; step < 20; ++step)
            {
                nextTimeIndex(bt);
                surfaceScalarField aPhi("aPhi", phiB*fvc::interpolate(a));
                scalarField ratio(a.size(), 0);
                if (model == "rateDilatancy")
                {
                    const volScalarField& c = rate(m()).grainFraction();
                    forAll(ratio, i)
                    {
                        ratio[i] = min(max(c[i]/max(a[i], 1e-12), 0.0), 0.64);
                    }
                }
                m->solveAlpha(a, aPhi);
                m->correctDensity(aPhi);
                if (model == "rateDilatancy" && step == 0)
                {
                    // the solid flux: the limited region flux times the
                    // upwind cell's c/alpha of the start of the step
                    const surfaceScalarField& gPhi =
                        bm.lookupObject<surfaceScalarField>("grainPhi0");
                    scalar err = 0;
                    forAll(gPhi, facei)
                    {
                        const label up =
                            phiB[facei] >= 0
                          ? bm.owner()[facei] : bm.neighbour()[facei];
                        err = max(err,
                            mag(gPhi[facei] - aPhi[facei]*ratio[up]));
                    }
                    close("rateDilatancy: solid flux = limited alphaPhi x "
                        "the upwind c/alpha (over max |alphaPhi|)",
                        err/gMax(mag(aPhi.primitiveField())), 0, 1e-14);
                }
                aMin = min(aMin, gMin(a.primitiveField()));
                aMax = max(aMax, gMax(a.primitiveField()));
                if (model == "rateDilatancy")
                {
                    const volScalarField& c = rate(m()).grainFraction();
                    cMin = min(cMin, gMin(c.primitiveField()));
                    cMax = max(cMax, gMax(c.primitiveField()));
                    const surfaceScalarField& gPhi =
                        bm.lookupObject<surfaceScalarField>("grainPhi0");
                    errRhoPhi = max(errRhoPhi, maxRelDiff
                    (
                        m->rhoPhi().primitiveField(),
                        gPhi.primitiveField()*(rhoP - rhoF)
                      + phiB.primitiveField()*rhoF
                    ));
                    errRho = max(errRho, maxRelDiff
                    (
                        m->rho().primitiveField(),
                        c.primitiveField()*(rhoP - rhoF) + rhoF
                    ));
                }
            }
            close(model + ": the region volume is conserved (20 steps)",
                gSum(a.primitiveField()*Vb)/Va0 - 1, 0, 1e-13);
            check(model + ": alpha stays in [0, 1] (min "
                + Foam::name(aMin) + ", max 1 + "
                + Foam::name(aMax - 1) + ")",
                aMin >= -1e-12 && aMax <= 1 + 1e-12, "out of bounds");
            check(model + ": the blob moved (max change of alpha > 0.1)",
                gMax(mag(a.primitiveField() - aStart)) > 0.1, "did not move");
            if (model == "rateDilatancy")
            {
                const scalarField& c =
                    rate(m()).grainFraction().primitiveField();
                close("rateDilatancy: the solid mass is conserved to "
                    "round-off (20 steps)", gSum(c*Vb)/Vc0 - 1, 0, 1e-13);
                check("rateDilatancy: c stays in [0, phiMax] (min "
                    + Foam::name(cMin) + ", max "
                    + Foam::name(cMax) + ")",
                    cMin >= -1e-12 && cMax <= 0.64 + 1e-12, "out of bounds");
                close("rateDilatancy: rhoPhi = grainPhi0 (rhoP - rhoF) + "
                    "phi rhoF every step", errRhoPhi, 0, 1e-13);
                close("rateDilatancy: rho = c (rhoP - rhoF) + rhoF every step",
                    errRho, 0, 1e-14);
                // not a check: region and solids are limited apart, so
                // that c/alpha drifts from phib at the front (a figure
                // for the log)
                Info<< "rateDilatancy: after 20 steps max |c - phib alpha| "
                    << gMax(mag(c - phib*a.primitiveField())) << nl;
            }
        }
    }
}


// ************************************************************************* //
