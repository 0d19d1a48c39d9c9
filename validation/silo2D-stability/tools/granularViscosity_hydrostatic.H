// VARIANT (diagnostic): viscosity from a hydrostatic pressure
// pHyd = rhoG |g| (z_s - z), z_s = highest cell centre with alpha > 0.5 (global)
// (granularHydrostatics::pressure of libgranularMixture without the alpha
// weighting, the formula this variant used when the study was made)
{
    volScalarField pHyd("pHyd", 0*p);
    granularHydrostatics::pressure(pHyd, alpha1, g, rhoG, false);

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
