// Dilation rate of the granular phase, alpha |gammaDot| tan(psi(phi, I)),
// from the packing after the transport step and the strain rate and
// pressure of the last iteration: the velocity divergence that pEqn.H
// imposes and the source of pfEqn.H (and of the next alpha step).
// The imposed divergence follows the rate law through a first-order lag
// of time constant dilatationRelaxationTime (tau): the pressure that
// creates a divergence in one step scales as rho S dx^2/deltaT, so a rate
// switching from step to step (through p -> I -> phi_eq) feeds back on
// itself; with tau much shorter than the shear time 1/|gammaDot| the lag
// leaves the physics, and any steady state, unchanged.
if (dilatant)
{
    const volScalarField gammaDot(granularViscosityModel::shearRate(U));
    const tmp<volScalarField> tI(rheology->I(gammaDot, p));
    const tmp<volScalarField> tIn(dilatancy->rateLawI(tI()));
    const volScalarField& In = tIn();
    const tmp<volScalarField> tS
    (
        dilatancy->dilatationRate
        (
            gammaDot, packingPtr(), In, alpha1, runTime.deltaTValue()
        )
    );
    const scalar w =
        runTime.deltaTValue()
       /(runTime.deltaTValue() + dilatancy->relaxationTime());
    volScalarField& S = dilatationPtr();
    S.primitiveFieldRef() += w*(tS().primitiveField() - S.primitiveField());
    S.correctBoundaryConditions();
}
