// The stability guard of the grain transport (stabilityGuard.H), after
// alphaEqnSubCycle.H.  The bounded (MULES) transport of alpha and of the
// solid fraction c = alpha phi keeps them non-negative only while the
// upwind part is bounded, i.e. while the outflow Courant number of every
// cell stays below 1.  A dilating cell has more outflow than inflow, so at
// maxCo / maxAlphaCo near 1 (whose damped step control overshoots by
// 5-15 %) c can undershoot.  Below c = -rhoAir/(rhoP - rhoAir) the mixture
// density is negative, the p_rgh Laplacian (weight deltaT/rho) is
// indefinite and its GAMG solve diverges to a floating-point exception
// (the main job at maxCo 1, validation/timeToAnswer).  The guard trips
// before that, when the mixture density falls below half the gas density,
// and stops the run as the time-step guard does.
{
    const scalar rhoMin = gMin(rho.primitiveField());
    if (rhoMin < 0.5*rhoAir.value())
    {
        stabilityGuardReason =
            "the mixture density fell to " + Foam::name(rhoMin)
          + " kg/m3, below half the gas density "
          + Foam::name(0.5*rhoAir.value())
          + " kg/m3: the grain transport undershot (outflow Courant number"
            " near 1; lower maxCo and maxAlphaCo)";
    }
}
