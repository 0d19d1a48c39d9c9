// VARIANT (diagnostic): viscosity from a hydrostatic pressure
// pHyd = rhoG |g| (z_s - z), z_s = highest cell centre with alpha > 0.5 (global)
{
    const vector gHat(g.value()/max(mag(g.value()), SMALL));
    const scalarField hC(-(mesh.C().primitiveField() & gHat));
    scalar hs = -GREAT;
    forAll(alpha1, celli)
    {
        if (alpha1[celli] > 0.5) { hs = max(hs, hC[celli]); }
    }
    reduce(hs, maxOp<scalar>());
    volScalarField pHyd("pHyd", 0*p);
    forAll(pHyd, celli)
    {
        pHyd[celli] = rhoG.value()*mag(g.value())*max(hs - hC[celli], 0);
    }
    pHyd.correctBoundaryConditions();

    const volScalarField gammaDot(std::sqrt(2.0)*mag(symm(fvc::grad(U))));
    const tmp<volScalarField> tetaG(rheology->eta(gammaDot, pHyd));

    eta = alpha1*tetaG() + alpha2*etaAir;
    eta.correctBoundaryConditions();

    if (pimple.finalIter())
    {
        inertialNumber = rheology->I(gammaDot, pHyd);
        illPosed = rheology->illPosed(inertialNumber, alpha1);
    }
}
