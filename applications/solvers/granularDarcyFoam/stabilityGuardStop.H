// The stability guard's stop (stabilityGuard.H), inside the time loop once
// setDeltaT.H or densityGuard.H has given a reason: write the state
// reached and end the run; runTime.run() then closes the function objects'
// records, and the code after the loop keeps that state as <time>.unstable
if (!stabilityGuardReason.empty())
{
    runTime.writeAndEnd();
    Info<< nl << "Stability guard: " << stabilityGuardReason
        << " at t = " << runTime.timeName() << " s; its state is kept as "
        << runTime.timeName() << ".unstable and the run stops" << nl
        << endl;
    continue;
}
