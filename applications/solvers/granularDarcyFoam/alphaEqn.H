// Bounded, conservative transport of the granular volume fraction (MULES)
// with interface compression; alphaPhi is the limited granular volume flux.
{
    // inletOutlet conditions must switch with the current flux, or a face
    // that turned to inflow would carry grains back in
    alpha1.correctBoundaryConditions();

    surfaceScalarField phic(cAlpha*mag(phi/mesh.magSf()));

    const volVectorField gradAlpha(fvc::grad(alpha1));
    const surfaceVectorField gradAlphaf(fvc::interpolate(gradAlpha));
    const surfaceScalarField nHatf
    (
        (gradAlphaf/(mag(gradAlphaf) + deltaN)) & mesh.Sf()
    );

    // No compression flux through non-coupled boundaries
    forAll(phic.boundaryField(), patchi)
    {
        if (!phic.boundaryField()[patchi].coupled())
        {
            phic.boundaryFieldRef()[patchi] = 0;
        }
    }

    const surfaceScalarField phir(phic*nHatf);

    alphaPhi =
        fvc::flux(phi, alpha1, "div(phi,alpha)")
      + fvc::flux
        (
           -fvc::flux(-phir, alpha2, "div(phirb,alpha)"),
            alpha1,
            "div(phirb,alpha)"
        );

    if (dilatant)
    {
        // The packing each cell's region volume holds at the start of the
        // step, c/alpha in [0, phiMax]: the face value of the solid flux.
        // Not the packing field, floored at phiMin for the physics, which
        // in a nearly empty free-surface cell (c/alpha << phiMin) let the
        // region flux carry out more solids than the cell held
        // (zeroGradient: on a boundary face the face value is the patch
        // value, so an outflow face carries its own cell's ratio; the ratio
        // of c's and alpha's patch values instead moved Q by 3e-6 and
        // changed the explicit-rate case of tests/stabilityGuard)
        volScalarField cPerAlpha
        (
            IOobject("cPerAlpha", runTime.timeName(), mesh),
            grainFractionPtr()
           /max(alpha1, dimensionedScalar("alphaSmall", dimless, 1e-12)),
            zeroGradientFvPatchScalarField::typeName
        );
        cPerAlpha.primitiveFieldRef() =
            max(min(cPerAlpha.primitiveField(), dilatancy->phiMax()), 0.0);
        cPerAlpha.correctBoundaryConditions();

        // d(alpha)/dt + div(alpha U) = alpha div(u_p): the granular region
        // grows with its own dilation (source = the mixture divergence)
        const tmp<volScalarField::Internal> tdivUp(imposedDilatation());
        MULES::explicitSolve
        (
            geometricOneField(),
            alpha1,
            phi,
            alphaPhi,
            zeroField(),
            tdivUp(),
            oneField(),
            zeroField()
        );

        // Solid fraction c = alpha phi: d(c)/dt + div(c U) = 0 with the
        // limited region flux times the face packing (upwind unless
        // fvSchemes names interpolate(packing)), itself limited by
        // MULES to keep c in [0, phiMax] (the region grows by its source,
        // the solids do not); conservative, so the solid mass balance is
        // exact to round-off
        volScalarField& c = grainFractionPtr();
        volScalarField& packing = packingPtr();
        grainPhi = alphaPhi*
        (
            packingSchemeGiven
          ? fvc::interpolate(cPerAlpha, phi, packingSchemeName)
          : upwind<scalar>(mesh, phi).interpolate(cPerAlpha)
        );
        const scalarField cMax(mesh.nCells(), dilatancy->phiMax());
        const scalarField cMin(mesh.nCells(), Zero);
        MULES::explicitSolve
        (
            geometricOneField(),
            c,
            phi,
            grainPhi,
            zeroField(),
            zeroField(),
            cMax,
            cMin
        );
        dilatancy->packing(c, alpha1, packing);
    }
    else
    {
        MULES::explicitSolve
        (
            geometricOneField(),
            alpha1,
            phi,
            alphaPhi,
            oneField(),
            zeroField()
        );
    }

    alpha2 = scalar(1) - alpha1;
    alpha2.correctBoundaryConditions();
}
