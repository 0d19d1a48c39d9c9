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
    volScalarField gammaDot(std::sqrt(2.0)*mag(symm(fvc::grad(U))));
    if (dilatancy->filterLength() > 0)
    {
        // Helmholtz filter over the length l: the shear rate that the law
        // sees cannot sharpen below l as the mesh is refined
        const dimensionedScalar l2
        (
            "l2", dimArea, sqr(dilatancy->filterLength())
        );
        volScalarField gammaDotFilter
        (
            IOobject("gammaDotFilter", runTime.timeName(), mesh),
            gammaDot,
            zeroGradientFvPatchScalarField::typeName
        );
        solve(fvm::Sp(dimensionedScalar("one", dimless, 1.0), gammaDotFilter)
            - fvm::laplacian(l2, gammaDotFilter) == gammaDot);
        gammaDot = max(gammaDotFilter, dimensionedScalar(gammaDot.dimensions(), Zero));
    }
    const volScalarField In(rheology->I(gammaDot, p));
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
