// Granular volume fraction, sub-cycled; alphaPhi0 receives the time average
// of the limited granular volume flux over the step (so that the discharged
// mass, rhoG sum(alphaPhi0) deltaT, balances the alpha update exactly)
{
    surfaceScalarField alphaPhi
    (
        IOobject("alphaPhi", runTime.timeName(), mesh),
        mesh,
        dimensionedScalar(phi.dimensions(), Zero)
    );

    // Solid volume flux of the sub-step (dilatancy only)
    surfaceScalarField grainPhi
    (
        IOobject("grainPhi", runTime.timeName(), mesh),
        mesh,
        dimensionedScalar(phi.dimensions(), Zero)
    );

    if (nAlphaSubCycles > 1)
    {
        const dimensionedScalar totalDeltaT = runTime.deltaT();
        alphaPhi0 = dimensionedScalar(phi.dimensions(), Zero);
        if (dilatant)
        {
            grainPhi0Ptr() = dimensionedScalar(phi.dimensions(), Zero);
        }

        for
        (
            subCycle<volScalarField> alphaSubCycle(alpha1, nAlphaSubCycles);
            !(++alphaSubCycle).end();
        )
        {
            #include "alphaEqn.H"
            alphaPhi0 += (runTime.deltaT()/totalDeltaT)*alphaPhi;
            if (dilatant)
            {
                grainPhi0Ptr() += (runTime.deltaT()/totalDeltaT)*grainPhi;
            }
        }
    }
    else
    {
        #include "alphaEqn.H"
        alphaPhi0 = alphaPhi;
        if (dilatant)
        {
            grainPhi0Ptr() = grainPhi;
        }
    }

    if (dilatant)
    {
        rhoPhi = mixtureDensity::massFlux
        (
            grainPhi0Ptr(), phi, rheology->rhoP(), rhoAir
        );
        rho == mixtureDensity::fromSolidFraction
        (
            grainFractionPtr(), rheology->rhoP(), rhoAir
        );

        const volScalarField& packing = packingPtr();
        const scalar Vg = gSum(alpha1.primitiveField()*mesh.V().field());
        Info<< "Packing: mean in the grains "
            << gSum((alpha1*packing)().primitiveField()*mesh.V().field())
              /max(Vg, VSMALL)
            << "  min " << gMin(packing.primitiveField())
            << "  solid mass " << rheology->rhoP().value()
              *gSum(grainFractionPtr().primitiveField()*mesh.V().field())
            << " kg (mesh)  grainFraction min "
            << gMin(grainFractionPtr().primitiveField()) << endl;
    }
    else
    {
        rhoPhi = mixtureDensity::massFlux(alphaPhi0, phi, rhoG, rhoAir);
        rho == mixtureDensity::twoRegion(alpha1, alpha2, rhoG, rhoAir);
    }

    Info<< "Granular volume fraction: mean "
        << alpha1.weightedAverage(mesh.V()).value()
        << "  min " << min(alpha1).value()
        << "  max " << max(alpha1).value() << endl;
}
