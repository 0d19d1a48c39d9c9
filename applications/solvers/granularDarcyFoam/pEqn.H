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
    const surfaceScalarField forcef
    (
        (-ghf*fvc::snGrad(rho) - fvc::snGrad(pf))*mesh.magSf()
    );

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
        HbyA = U - rAU*faceReconstruct
        (
            forcef - fvc::snGrad(p_rgh)*mesh.magSf()
        );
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
        if (dilatant)
        {
            // div(phi) = alpha div(u_p), the dilation of the grains
            p_rghEqn += dilatationPtr()();
        }
        // Grains cannot pull on each other: where the granular region's
        // pressure is negative (at the last solution) they separate at
        // the rate alpha (-p)/zeta (zeta = tensionViscosity), implicit in
        // p = p_rgh + rho gh, so that p -> 0 there as zeta -> 0
        tmp<volScalarField> tTensionCoeff;
        if (tensionDilatationPtr.valid())
        {
            tTensionCoeff =
                alpha1*neg(p)
               /dimensionedScalar
                (
                    "tensionViscosity", dimPressure*dimTime,
                    dilatancy->tensionViscosity()
                );
            p_rghEqn -= fvm::Sp(tTensionCoeff(), p_rgh);
            p_rghEqn -= tTensionCoeff()*rho*gh;
        }

        p_rghEqn.setReference(pRefCell, getRefCellValue(p_rgh, pRefCell));

        p_rghEqn.solve(mesh.solver(p_rgh.select(pimple.finalInnerIter())));

        if (pimple.finalNonOrthogonalIter())
        {
            phi = phiHbyA - p_rghEqn.flux();

            p_rgh.relax();

            U = HbyA + rAU*faceReconstruct((phig - p_rghEqn.flux())/rAUf);
            U.correctBoundaryConditions();
            fvOptions.correct(U);

            if (tTensionCoeff.valid())
            {
                // the separation rate this solution imposed (the flux's
                // divergence holds it): the next alpha step's source
                volScalarField& T = tensionDilatationPtr();
                T = -tTensionCoeff()*(p_rgh + rho*gh);
                T.correctBoundaryConditions();
                const scalar Vt = gSum
                (
                    neg(-T.primitiveField())*mesh.V().field()
                );
                Info<< "Tension: " << Vt << " m3 (mesh) of grains separating, max "
                    << "rate " << gMax(T.primitiveField()) << " 1/s" << endl;
            }
        }
    }

    if (dilatant)
    {
        // Continuity error against the imposed dilation
        const volScalarField::Internal contErr
        (
            fvc::div(phi)().internalField() - imposedDilatation()()
        );
        const scalar sumLocalContErr = runTime.deltaTValue()
           *mag(contErr)().weightedAverage(mesh.V()).value();
        const scalar globalContErr = runTime.deltaTValue()
           *contErr.weightedAverage(mesh.V()).value();
        cumulativeContErr += globalContErr;
        Info<< "time step continuity errors (against the dilation) : sum local = "
            << sumLocalContErr << ", global = " << globalContErr
            << ", cumulative = " << cumulativeContErr << endl;
    }
    else
    {
        #include "continuityErrs.H"
    }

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
