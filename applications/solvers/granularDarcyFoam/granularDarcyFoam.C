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
    granularDarcyFoam

Group
    grpMultiphaseSolvers

Description
    Transient solver for the discharge of a dense granular medium from a
    silo, tracked against air with a bounded, conservative volume fraction
    (MULES), with the mu(I) rheology and, optionally, the coupling with the
    interstitial gas through a Darcy-Forchheimer pore pressure
    (Zhou et al. 2019, Phys. Rev. Fluids 4, 124305, Eqs. 9-16):

    \f[
        \ddt{\rho U} + \div(\rho U U) - \div(\eta (\grad U + \grad U^T))
      = - \grad p - \grad p_f + \rho g + f_w
    \f]
    \f[
        \div(K \grad p_f) = 0, \qquad
        K = \frac{2}{a + \sqrt{a^2 + 4 b |\grad p_f|}}
    \f]

    with \f$ \rho = \alpha \phi_b \rho_p + (1 - \alpha)\rho_f \f$, the
    granular viscosity \f$ \eta(|\dot\gamma|, p) \f$ from a runtime-selected
    granularViscosityModel evaluated with the mechanical pressure p (clipped
    at zero), f_w the optional quasi-2D wall friction of Eq. (14) and
    a, b the Ergun/Darcy coefficients of the bed (multiplied by zetaInf in
    the air).  -grad p_f enters the face fluxes with the buoyancy term, so
    that it cannot drive a checkerboard.  The transposed viscous stress is
    explicit; an implicit Laplacian of stabilisation (added and subtracted)
    makes its lagging dissipative.

    \heading Required fields
    \plaintable
        alpha.grains | granular volume fraction (VOF) [-]
        U            | velocity [m/s]
        p_rgh        | p - rho g.(h - hRef) [Pa]
        pf           | pore (gas) pressure [Pa], with gasModel Darcy or
                       Forchheimer
    \endplaintable

    \heading Dictionaries
    \plaintable
        constant/granularProperties | phib, rheology (granularViscosityModel)
                                      and optional wallFriction {W muW}
                                      (quasi2DWallFriction)
        constant/gasProperties      | rhoF, etaF, gasModel (none, Darcy,
                                      Forchheimer), permeabilityModel,
                                      zetaInf
        system/controlDict          | maxCo, maxAlphaCo, maxDeltaT and
                                      the stability guard (stabilityGuard.H):
                                      minDeltaT (default 1e-8 s) and
                                      maxCoRatio (default 10), and a
                                      mixture density below half the gas
                                      density (densityGuard.H); a tripped run
                                      writes its state as <time>.unstable
                                      (moving no time directory) and stops
                                      with a fatal error.  These, deltaT,
                                      writeInterval and endTime are
                                      range-checked before the case is
                                      touched (caseChecks::checkRunControls)
        system/fvSolution PIMPLE    | pressureCoupling (projection, PISO;
                                      default projection),
                                      hydrostaticInitialisation (default
                                      true: granularHydrostatics),
                                      transposeStabilisation (default 1),
                                      rhieChowCourant (default 0; > 0, with
                                      projection only: the Rhie-Chow weight
                                      of the face flux, on the internal
                                      faces and those of the patches where
                                      the pressure is given, no less than
                                      the time step of that Courant number
                                      (a ddtCorr of the projection), so
                                      that a steady state does not depend
                                      on deltaT below it, pEqn.H; the
                                      case template sets 0.2)
    \endplaintable

    Word options are Enums (solverOptions.H): a bad value stops with the
    file, the keyword, the value and the valid choices.

    The GAMG solves (pf, U, p_rgh) share one agglomeration, OpenFOAM's one
    per mesh, made by the first of them: entries of system/fvSolution that
    ask for different ones (nCellsInCoarsestLevel, agglomerator,
    mergeLevels, processorAgglomerator) get a warning at start-up
    (checkGAMGAgglomeration.H).

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "subCycle.H"
#include "pimpleControl.H"
#include "fvOptions.H"
#include "granularViscosityModel.H"
#include "granularPhaseModel.H"
#include "poreGasModel.H"
#include "quasi2DWallFriction.H"
#include "granularHydrostatics.H"
#include "caseChecks.H"
#include "checkedEntries.H"
#include "solverOptions.H"
#include "zeroGradientFvPatchFields.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

int main(int argc, char *argv[])
{
    argList::addNote
    (
        "Granular discharge from silos: mu(I) continuum against air (VOF),"
        " with a Darcy-Forchheimer pore-pressure coupling"
    );

    #include "postProcess.H"

    #include "addCheckCaseOptions.H"
    #include "setRootCaseLists.H"

    // The run controls of system/controlDict in range, and an incomplete
    // latest time directory (a run killed while it wrote) set apart, before
    // Time chooses its start time and before anything is written
    // (libgranularCaseChecks)
    const caseChecks::runControls runControls
    (
        caseChecks::checkRunControls(args)
    );
    caseChecks::restartFromLastComplete(args);

    #include "createTime.H"
    caseChecks::setLogPrecision();
    #include "createMesh.H"
    #include "createControl.H"
    #include "createTimeControls.H"
    #include "createFields.H"
    #include "faceReconstruct.H"

    // Start-up checks (libgranularCaseChecks): unknown keywords, alpha.grains
    // in [0, 1], a grain smaller than the silo and the orifice, the GAMG
    // solves' shared agglomeration
    caseChecks::checkKeywords
    (
        mesh, granularProperties, gasProperties, rheology(), grains(), gas()
    );
    caseChecks::checkGranularFraction(alpha1);
    caseChecks::checkGrainSize(mesh, rheology->d().value(), granularProperties);
    {
        wordList solves(grains->solverNames());
        solves.append(gas->solverNames());
        solves.append(wordList({"U", "UFinal", "p_rgh", "p_rghFinal"}));
        caseChecks::checkGAMGAgglomeration(mesh, solves);
    }

    #include "initContinuityErrs.H"

    // N_v, N_i of Eq. (22) and the orifice area of the case's analytical
    // model, if it has one
    caseChecks::analyticalStatement(mesh, gasProperties, gas());
    #include "CourantNo.H"
    #include "setInitialDeltaT.H"
    #include "stabilityGuard.H"

    Info<< "\nStarting time loop\n" << endl;

    while (runTime.run())
    {
        #include "readTimeControls.H"
        #include "CourantNo.H"
        #include "alphaCourantNo.H"
        #include "setDeltaT.H"

        ++runTime;

        Info<< "Time = " << runTime.timeName() << nl << endl;

        while (pimple.loop())
        {
            // Profiling scopes of the steps (system/controlDict profiling
            // { active true; }: time/uniform/profiling)
            if (pimple.firstIter())
            {
                addProfiling(profAlpha, "granularDarcyFoam::alphaEqn");
                #include "alphaEqnSubCycle.H"
                #include "densityGuard.H"
                endProfiling(profAlpha);
                if (!stabilityGuardReason.empty())
                {
                    break;
                }
                addProfiling(profDil, "granularDarcyFoam::dilatation");
                grains->correct(U, p);
                endProfiling(profDil);
                addProfiling(profPf, "granularDarcyFoam::pfEqn");
                gas->correct(alpha1, grains->gasPacking(), grains->gasSource());
                endProfiling(profPf);
            }

            addProfiling(profEta, "granularDarcyFoam::granularViscosity");
            #include "granularViscosity.H"
            endProfiling(profEta);
            addProfiling(profU, "granularDarcyFoam::UEqn");
            #include "UEqn.H"
            endProfiling(profU);

            while (pimple.correct())
            {
                addProfiling(profP, "granularDarcyFoam::pEqn");
                #include "pEqn.H"
            }
        }

        // densityGuard.H tripped in this step: keep the state reached
        #include "stabilityGuardStop.H"

        if (runTime.writeTime())
        {
            // the share of the granular region where plain mu(I) is
            // ill-posed, extreme viscosities, and the gas at the orifice
            addProfiling(profDiag, "granularDarcyFoam::diagnostics");
            Info<< "Granular rheology: ill-posed share of the granular region "
                << rheology->illPosedFraction(inertialNumber, alpha1)
                << ", eta min " << min(eta).value() << " max "
                << max(eta).value() << " Pa s" << endl;
            gas->writeDiagnostics(grains->packing(), rhoG, g);
            endProfiling(profDiag);
        }

        runTime.write();

        runTime.printExecutionTime(Info);
    }

    if (!stabilityGuardReason.empty())
    {
        // The latest regular write at or before the stop (the start
        // directory at the latest), from which a restart starts; the
        // state reached is beside it, stabilityGuardStop.H
        word lastGood("none");
        for (const instant& t : runTime.times())
        {
            if (t.value() < runTime.value() + 0.5*runTime.deltaTValue())
            {
                lastGood = t.name();
            }
        }
        FatalErrorInFunction
            << "the run became unstable: " << stabilityGuardReason
            << " at t = " << runTime.value() << " s (the guard's entries"
            << " minDeltaT and maxCoRatio are in "
            << runTime.controlDict().name() << ")." << nl
            << "    The state it reached is kept as "
            << stabilityGuardKept << "; the latest regular write, "
            << lastGood << ", is where a restart starts from, once the"
            << " cause is changed (time step, mesh or model coefficients;"
            << " validation/stabilityMap and validation/dilatancy list what"
            << " fails where)." << exit(FatalError);
    }

    Info<< "End\n" << endl;

    return 0;
}


// ************************************************************************* //
