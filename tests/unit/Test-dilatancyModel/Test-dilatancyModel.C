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

Description
    Unit tests of libdilatancyModels: the PailhaPouliquen equilibrium
    packing, dilatancy angle and its clip against hand-computed values,
    the linearly implicit dilation rate in its two forms (target: monotone
    relaxation of phi towards phi_eq at any |gammaDot| deltaT; lag, the
    default: the fixed point is the target rate, monotone up to strain
    steps of 0.1 and converging beyond), the bounded packing c/alpha,
    the none model, and bad input.

\*---------------------------------------------------------------------------*/

#include "unitTest.H"
#include "dilatancyModel.H"
#include "PailhaPouliquen.H"
#include "IStringStream.H"
#include "testMesh.H"
#include "testCase.H"
#include "OFstream.H"
#include "OSspecific.H"

using namespace Foam;
using namespace unitTest;

dictionary granularDict(const string& body)
{
    IStringStream is(body);
    return dictionary(is);
}


int main()
{
    setUp();
    const scalar phib = 0.6;

    // --- PailhaPouliquen against hand values --------------------------------
    {
        autoPtr<dilatancyModel> m
        (
            dilatancyModel::New
            (
                granularDict("dilatancyModel PailhaPouliquen;"
                    " PailhaPouliquenCoeffs { K 4; b 0.31; phiMin 0.3;"
                    " implicitRateForm target; }"),
                phib
            )
        );
        check("PailhaPouliquen: active()", m->active(), "false");
        close("phi_eq(0) = phib", m->phiEq(0), 0.6, 1e-15);
        close("phi_eq(1) = phib/(1 + b)", m->phiEq(1), 0.6/1.31, 1e-15);
        close("phi_eq(10) floored at phiMin", m->phiEq(10), 0.3, 1e-15);
        close("phi_eq(GREAT) (p = 0) floored", m->phiEq(GREAT), 0.3, 1e-15);
        close("tan(psi)(0.5, I 1) = K (phi - phi_eq)", m->tanPsi(0.5, 1),
            4*(0.5 - 0.6/1.31), 1e-14);
        close("tan(psi) clipped at +tanPsiMax", m->tanPsi(0.6, 1), 0.4, 1e-15);
        close("tan(psi) clipped at -tanPsiMax", m->tanPsi(0.4, 0), -0.4,
            1e-15);
        close("dilatation rate, linearly implicit: 10*tanpsi/(1 + 0.01*10*0.5*4)",
            m->dilatationRate(10, 0.5, 1, 0.01),
            10*4*(0.5 - 0.6/1.31)/1.2, 1e-14);
        close("dilatation rate: deltaT -> 0 gives |gammaDot| tan(psi)",
            m->dilatationRate(-10, 0.5, 1, 0), 10*4*(0.5 - 0.6/1.31), 1e-14);
        close("packing c/alpha", m->packing(0.3, 0.5), 0.6, 1e-15);
        close("packing floored at phiMin", m->packing(0.05, 0.5), 0.3, 1e-15);
        close("packing capped at phiMax (default 0.64)",
            m->packing(0.7, 1.0), 0.64, 1e-15);
        close("packing = phib where alpha < 1e-3", m->packing(0, 1e-4), 0.6,
            1e-15);
        close("default relaxation time 3e-3 s", m->relaxationTime(), 3e-3,
            1e-15);

        // Relaxation D phi/Dt = -phi S towards phi_eq(I = 1), explicit in
        // phi with the implicit rate: monotone, no overshoot, for strain
        // increments |gammaDot| deltaT from 0.01 to 100
        for (const scalar gdt : {0.01, 1.0, 100.0})
        {
            scalar phi = 0.6;
            bool monotone = true;
            for (int n = 0; n < 20000; ++n)
            {
                const scalar S = m->dilatationRate(gdt, phi, 1, 1);
                const scalar phiNew = phi*(1 - S);
                if (phiNew > phi || phiNew < 0.6/1.31 - 1e-12)
                {
                    monotone = false;
                }
                phi = phiNew;
            }
            check("relaxation monotone to phi_eq, gammaDot deltaT "
                + std::to_string(gdt), monotone, "overshoot");
            close("relaxation reaches phi_eq, gammaDot deltaT "
                + std::to_string(gdt), phi, 0.6/1.31, 1e-6);
        }
    }

    // --- implicitRateForm lag (the default): the target explicit, the
    // linearisation in the lag's weight w' = w/(1 + w deltaT k) ----------
    {
        autoPtr<dilatancyModel> m
        (
            dilatancyModel::New
            (
                granularDict("dilatancyModel PailhaPouliquen;"
                    " PailhaPouliquenCoeffs { K 4; b 0.31; phiMin 0.3; }"),
                phib
            )
        );
        const scalar peq = 0.6/1.31;
        close("lag: the target is |gammaDot| tan(psi) whatever deltaT",
            m->dilatationRate(10, 0.5, 1, 0.01), 10*4*(0.5 - peq), 1e-14);
        close("lag: rateStiffness k = |gammaDot| phi K = 10 x 0.5 x 4",
            m->rateStiffness(-10, 0.5, 1), 20, 1e-15);
        close("lag: w' = w/(1 + w deltaT k) = 0.5/(1 + 0.5 x 0.01 x 20)",
            m->implicitLagWeight(0.5, 10, 0.5, 1, 0.01), 0.5/1.1, 1e-15);
        {
            // the fixed point at a held packing (an Eulerian steady state:
            // advection holds phi): D = the target, not the target over
            // 1 + deltaT k as the target form has it
            scalar D = 0;
            for (int n = 0; n < 2000; ++n)
            {
                D += m->implicitLagWeight(0.5, 10, 0.5, 1, 0.01)
                   *(m->dilatationRate(10, 0.5, 1, 0.01) - D);
            }
            close("lag: the fixed point at a held packing is |gammaDot| "
                "tan(psi)", D, 10*4*(0.5 - peq), 1e-12);
        }
        // Relaxation D phi/Dt = -phi D of a sheared cell towards phi_eq
        // (deltaT 1, w = deltaT/(deltaT + tau)): monotone for strain
        // increments |gammaDot| deltaT up to 0.1, and converging but
        // overshooting for 0.5 and 1 (the lag form is stable, not
        // monotone, beyond the solver's strain steps; the target form
        // above is monotone at any step, but its fixed point moves)
        for (const scalar gdt : {0.01, 0.1, 0.5, 1.0})
        {
            const scalar w = 1/(1 + m->relaxationTime());
            scalar phi = 0.6, D = 0, phiLow = 1;
            bool monotone = true;
            for (int n = 0; n < 20000; ++n)
            {
                D += m->implicitLagWeight(w, gdt, phi, 1, 1)
                   *(m->dilatationRate(gdt, phi, 1, 1) - D);
                const scalar phiNew = phi*(1 - D);
                if (phiNew > phi + 1e-15 || phiNew < peq - 1e-12)
                {
                    monotone = false;
                }
                phi = phiNew;
                phiLow = min(phiLow, phi);
            }
            if (gdt < 0.2)
            {
                check("lag: relaxation monotone to phi_eq, gammaDot deltaT "
                    + std::to_string(gdt), monotone, "overshoot");
            }
            else
            {
                check("lag: relaxation stays within 15 % of phi_eq,"
                    " gammaDot deltaT " + std::to_string(gdt),
                    phiLow > 0.85*peq, std::to_string(phiLow));
            }
            close("lag: relaxation reaches phi_eq, gammaDot deltaT "
                + std::to_string(gdt), phi, peq, 1e-6);
        }
    }

    // --- implicitRate no: the rate explicit in the packing (a probe) -----
    {
        autoPtr<dilatancyModel> m
        (
            dilatancyModel::New
            (
                granularDict("dilatancyModel PailhaPouliquen;"
                    " PailhaPouliquenCoeffs { K 4; b 0.31; phiMin 0.3;"
                    " implicitRate no; }"),
                phib
            )
        );
        close("implicitRate no: the rate is |gammaDot| tan(psi) whatever"
            " deltaT", m->dilatationRate(10, 0.5, 1, 0.01),
            10*4*(0.5 - 0.6/1.31), 1e-14);
    }

    // --- none: the paper's incompressible continuum ------------------------
    {
        autoPtr<dilatancyModel> m
        (
            dilatancyModel::New(granularDict("phib 0.6;"), phib)
        );
        check("default model is none", m->type() == "none", m->type());
        check("none: not active", !m->active(), "active");
        close("none: phi_eq = phib", m->phiEq(5), 0.6, 1e-15);
        close("none: no dilation", m->dilatationRate(100, 0.6, 5, 1e-3), 0,
            1e-15);
    }

    // --- The grain-scale filter of I (nonlocalLength) ---------------------
    // 1D: I = 1 for x > x0, 0 below, on 400 cells of 0.05 mm; the filter
    // I_l - l^2 I_l'' = I with l = 1 mm has, far from the ends (zero
    // gradient), I_l = exp((x - x0)/l)/2 below x0 and 1 - exp(-(x - x0)/l)/2
    // above.  Second-order FV: max error (dx/l)^2/8 = 3e-4.
    {
        const fileName caseDir("/tmp/gdfUnitTestNonlocal");
        writeSystemFiles(caseDir, "Inonlocal { solver PCG; preconditioner DIC;"
            " tolerance 1e-12; relTol 0; }", "steadyState");
        autoPtr<Time> runTimePtr(testTime("gdfUnitTestNonlocal"));
        const label n = 400;
        const scalar L = 0.02, x0 = 0.01, l = 1e-3;
        autoPtr<fvMesh> meshPtr
        (
            boxMesh(runTimePtr(), n, 1, 1, vector(L, 1e-3, 1e-3),
                IOobject::READ_IF_PRESENT)
        );
        const fvMesh& mesh = meshPtr();
        volScalarField I
        (
            IOobject("I", runTimePtr().timeName(), mesh),
            mesh,
            dimensionedScalar(dimless, Zero)
        );
        forAll(I, celli)
        {
            I[celli] = mesh.C()[celli].x() > x0 ? 1 : 0;
        }

        autoPtr<dilatancyModel> local
        (
            dilatancyModel::New(granularDict("dilatancyModel PailhaPouliquen;"
                " PailhaPouliquenCoeffs { b 0.7; phiMin 0.3; }"), phib)
        );
        close("ISaturation = (phib/phiMin - 1)/b", local->ISaturation(),
            (0.6/0.3 - 1)/0.7, 1e-14);
        close("nonlocalLength defaults to 0", local->nonlocalLength(), 0, 0);
        autoPtr<dilatancyModel> sq
        (
            dilatancyModel::New(granularDict("dilatancyModel PailhaPouliquen;"
                " PailhaPouliquenCoeffs { b 1.5; n 2; phiMin 0.3; }"), phib)
        );
        close("n 2: phi_eq(0.4) = phib/(1 + (b I)^2)", sq->phiEq(0.4),
            0.6/(1 + 0.36), 1e-14);
        close("n 2: ISaturation = (phib/phiMin - 1)^(1/2)/b",
            sq->ISaturation(), 1/1.5, 1e-14);
        close("n 2: phi_eq(ISaturation) = phiMin", sq->phiEq(1/1.5), 0.3,
            1e-12);
        check("localPermeability defaults to yes", local->localPermeability(),
            "no");
        check("localPermeability no is read",
            !dilatancyModel::New(granularDict("dilatancyModel PailhaPouliquen;"
                " PailhaPouliquenCoeffs { localPermeability no; }"), phib)
                ->localPermeability(), "yes");
        close("tensionViscosity defaults to 0 (the continuum may carry "
            "tension)", local->tensionViscosity(), 0, 0);
        close("tensionViscosity 0.1 Pa s is read",
            dilatancyModel::New(granularDict("dilatancyModel PailhaPouliquen;"
                " PailhaPouliquenCoeffs { tensionViscosity 0.1; }"), phib)
                ->tensionViscosity(), 0.1, 1e-15);
        close("permeabilityDilation defaults to 1: the gas sees phi",
            local->permeabilityPacking(0.45), 0.45, 1e-15);
        close("permeabilityDilation 0.6: the gas sees phib - 0.6 (phib - phi)",
            dilatancyModel::New(granularDict("dilatancyModel PailhaPouliquen;"
                " PailhaPouliquenCoeffs { permeabilityDilation 0.6; }"), phib)
                ->permeabilityPacking(0.45), 0.6 - 0.6*0.15, 1e-15);
        close("localPermeability no: the gas sees phib",
            dilatancyModel::New(granularDict("dilatancyModel PailhaPouliquen;"
                " PailhaPouliquenCoeffs { localPermeability no; }"), phib)
                ->permeabilityPacking(0.45), 0.6, 0);
        close("l = 0: the rate law's I is I itself",
            max(mag(local->rateLawI(I)().primitiveField()
              - I.primitiveField())), 0, 0);

        autoPtr<dilatancyModel> nl
        (
            dilatancyModel::New(granularDict("dilatancyModel PailhaPouliquen;"
                " PailhaPouliquenCoeffs { b 0.7; phiMin 0.3;"
                " nonlocalLength 1e-3; }"), phib)
        );
        const volScalarField Il(nl->rateLawI(I));
        scalar err = 0;
        forAll(Il, celli)
        {
            const scalar x = mesh.C()[celli].x();
            const scalar exact =
                x < x0 ? 0.5*Foam::exp((x - x0)/l) : 1 - 0.5*Foam::exp(-(x - x0)/l);
            err = max(err, mag(Il[celli] - exact));
        }
        close("filtered step against exp((x - x0)/l)/2 (max error)", err, 0,
            1e-3);

        // I = GREAT (p = 0) is clipped at ISaturation before the filter
        I.primitiveFieldRef() = GREAT;
        const volScalarField Ig(nl->rateLawI(I));
        close("I = GREAT: the filtered I is ISaturation",
            max(Ig.primitiveField()), nl->ISaturation(), 1e-9);
        close("  and so is its minimum", min(Ig.primitiveField()),
            nl->ISaturation(), 1e-9);
    }

    // --- Bad input -----------------------------------------------------------
    expectFatal("unknown model lists the valid ones",
        [&](){ dilatancyModel::New(granularDict("dilatancyModel Roux;"), phib); },
        {"Roux", "dilatancyModel", "PailhaPouliquen", "none"});
    expectFatal("K <= 0 names 'K' and its range",
        [&](){ dilatancyModel::New(granularDict("dilatancyModel PailhaPouliquen;"
            " PailhaPouliquenCoeffs { K -1; }"), phib); },
        {"'K'", "(0, 100]"});
    expectFatal("phiMin above phib names 'phiMin'",
        [&](){ dilatancyModel::New(granularDict("dilatancyModel PailhaPouliquen;"
            " PailhaPouliquenCoeffs { phiMin 0.7; }"), phib); },
        {"'phiMin'", "(0, 0.6]"});
    expectFatal("tanPsiMax above 1 names 'tanPsiMax'",
        [&](){ dilatancyModel::New(granularDict("dilatancyModel PailhaPouliquen;"
            " PailhaPouliquenCoeffs { tanPsiMax 2; }"), phib); },
        {"'tanPsiMax'"});
    expectFatal("negative relaxation time names it",
        [&](){ dilatancyModel::New(granularDict("dilatancyModel PailhaPouliquen;"
            " PailhaPouliquenCoeffs { dilatationRelaxationTime -1; }"), phib); },
        {"'dilatationRelaxationTime'"});

    expectFatal("n outside [0.5, 4] names 'n' and its range",
        [&](){ dilatancyModel::New(granularDict("dilatancyModel PailhaPouliquen;"
            " PailhaPouliquenCoeffs { n 5; }"), phib); },
        {"'n'", "[0.5, 4]"});
    expectFatal("permeabilityDilation outside [0, 1] names it and its range",
        [&](){ dilatancyModel::New(granularDict("dilatancyModel PailhaPouliquen;"
            " PailhaPouliquenCoeffs { permeabilityDilation 1.5; }"), phib); },
        {"'permeabilityDilation'", "[0, 1]"});
    expectFatal("localPermeability no with permeabilityDilation names both",
        [&](){ dilatancyModel::New(granularDict("dilatancyModel PailhaPouliquen;"
            " PailhaPouliquenCoeffs { localPermeability no;"
            " permeabilityDilation 0.5; }"), phib); },
        {"'localPermeability no'", "'permeabilityDilation'"});
    expectFatal("negative tensionViscosity names it",
        [&](){ dilatancyModel::New(granularDict("dilatancyModel PailhaPouliquen;"
            " PailhaPouliquenCoeffs { tensionViscosity -0.1; }"), phib); },
        {"'tensionViscosity'"});
    expectFatal("tensionViscosity in the wrong units names it",
        [&](){ dilatancyModel::New(granularDict("dilatancyModel PailhaPouliquen;"
            " PailhaPouliquenCoeffs { tensionViscosity [0 2 -1 0 0 0 0] 0.1; }"),
            phib); },
        {"'tensionViscosity'"});
    expectFatal("negative nonlocalLength names it",
        [&](){ dilatancyModel::New(granularDict("dilatancyModel PailhaPouliquen;"
            " PailhaPouliquenCoeffs { nonlocalLength -1e-3; }"), phib); },
        {"'nonlocalLength'"});

    expectFatal("misspelt coefficient names the nearest valid one",
        [&](){ dilatancyModel::New(granularDict("dilatancyModel PailhaPouliquen;"
            " PailhaPouliquenCoeffs { KK 4; }"), phib); },
        {"KK", "'K'"});
    expectFatal("misspelt Coeffs sub-dictionary is not ignored",
        [&](){ dilatancyModel::New(granularDict("dilatancyModel PailhaPouliquen;"
            " PailhaPouliquenCoefs { K 4; }"), phib); },
        {"PailhaPouliquenCoefs", "PailhaPouliquenCoeffs"});

    return summary();
}


// ************************************************************************* //
