// Pressure-velocity coupling.
//
// projection (default): incremental projection with the inertial weight
//     D = deltaT/rho: U* from the implicit momentum predictor (old pressure),
//     the old face forces removed, then div(D grad p_rgh) = div(phiHbyA).
//     Unlike PISO's 1/A weighting, it converges in one corrector whatever
//     the viscosity (eta up to etaMax ~ 1e3-1e4 Pa s in the static bulk,
//     where PISO's neighbour-neglect error is of the order of the
//     correction itself).
// PISO: the interFoam coupling with 1/A, for comparison.
{
    // forcef, the buoyancy and pore-pressure face forces: UEqn.H

    const volScalarField rAU
    (
        "rAU",
        projection ? runTime.deltaT()/rho : 1.0/UEqn.A()
    );
    const surfaceScalarField rAUf("rAUf", fvc::interpolate(rAU));

    volVectorField HbyA("HbyA", U);
    if (projection)
    {
        // U* without the pressure and body forces it was predicted with
        // (UEqn.H's forceU; a later corrector: at the corrected pressure)
        if (pimple.corrPISO() == 1)
        {
            HbyA = U - rAU*tforceU();
        }
        else
        {
            HbyA = U - rAU*faceReconstruct
            (
                forcef - fvc::snGrad(p_rgh)*mesh.magSf()
            );
        }
    }
    else
    {
        HbyA = rAU*UEqn.H();
    }
    HbyA = constrainHbyA(HbyA, U, p_rgh);

    surfaceScalarField phiHbyA("phiHbyA", fvc::flux(HbyA));
    if (!projection)
    {
        phiHbyA += fvc::interpolate(rho*rAU)*fvc::ddtCorr(U, phi);
    }
    else if (rhieChowCourant > 0)
    {
        // The face flux's Rhie-Chow term, rAUf (F - grad p)_f less the
        // interpolated cell force, keeps the collocated pressure from an
        // odd-even mode; its weight deltaT/rho vanishes with the step.
        // With rhieChowCourant the old mismatch of the face flux and the
        // cell velocity, e = phi - flux(U) at the last step, is carried
        // with the weight c = 1 - deltaT/tau_RC (a ddtCorr): at a steady
        // state e = RC/(1 - c), the Rhie-Chow term of weight tau_RC/rho,
        // whatever deltaT < tau_RC.  tau_RC = Co_RC/max(0.5 sum|phi|/V),
        // the step of Courant number Co_RC, within maxDeltaT.  The smooth
        // part of the pressure is projected with deltaT/rho as before.
        // On the faces of the patches where the pressure is given (the
        // orifice, an open top) as on the internal faces: the outflow's
        // face flux carries the same Rhie-Chow term against the
        // zero-gradient cell velocity, and with the weight deltaT/rho
        // there the steady discharge fell with the time step (by 1.6 %
        // from maxCo 0.2 to 0.025 on the main job's mesh).  Zero on the
        // other non-coupled patches (the walls' flux is given)
        const scalar maxRate = gMax
        (
            0.5*fvc::surfaceSum(mag(phi.oldTime()))().primitiveField()
           /mesh.V().field()
        );
        const scalar tauRC =
            min(rhieChowCourant/max(maxRate, VSMALL), maxDeltaT);
        const scalar cRC = 1 - runTime.deltaTValue()/tauRC;
        if (cRC > 0)
        {
            surfaceScalarField phiMismatch
            (
                "phiMismatch", phi.oldTime() - fvc::flux(U.oldTime())
            );
            forAll(phiMismatch.boundaryField(), patchi)
            {
                fvsPatchScalarField& pm =
                    phiMismatch.boundaryFieldRef()[patchi];
                if
                (
                    !pm.coupled()
                 && !p_rgh.boundaryField()[patchi].fixesValue()
                )
                {
                    pm = 0;
                }
            }
            phiHbyA += cRC*phiMismatch;
        }
    }
    adjustPhi(phiHbyA, U, p_rgh);

    // Body forces on faces: buoyancy and the pore-pressure gradient
    const surfaceScalarField phig(forcef*rAUf);
    phiHbyA += phig;

    constrainPressure(p_rgh, U, phiHbyA, rAUf);

    while (pimple.correctNonOrthogonal())
    {
        fvScalarMatrix p_rghEqn
        (
            fvm::laplacian(rAUf, p_rgh) == fvc::div(phiHbyA)
        );
        // The divergence the grains impose (the dilation of the region)
        // and what the granular phase adds to the equation
        grains->pressureSource(p_rghEqn, p, gh);

        p_rghEqn.setReference(pRefCell, getRefCellValue(p_rgh, pRefCell));

        p_rghEqn.solve(mesh.solver(p_rgh.select(pimple.finalInnerIter())));

        if (pimple.finalNonOrthogonalIter())
        {
            phi = phiHbyA - p_rghEqn.flux();

            p_rgh.relax();

            U = HbyA + rAU*faceReconstruct((phig - p_rghEqn.flux())/rAUf);
            U.correctBoundaryConditions();
            fvOptions.correct(U);

            grains->pressureSolved(p_rgh, gh);
        }
    }

    // Continuity error against the divergence the grains impose
    grains->continuityErrors(phi, cumulativeContErr);

    p == p_rgh + rho*gh;

    if (p_rgh.needReference())
    {
        p += dimensionedScalar
        (
            "p", p.dimensions(), pRefValue - getRefCellValue(p, pRefCell)
        );
        p_rgh = p - rho*gh;
    }
}
