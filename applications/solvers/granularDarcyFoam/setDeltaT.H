// Time step from the Courant numbers: immediate reduction, damped increase
if (adjustTimeStep)
{
    const scalar maxDeltaTFact =
        min(maxCo/(CoNum + SMALL), maxAlphaCo/(alphaCoNum + SMALL));
    const scalar deltaTFact =
        min(min(maxDeltaTFact, 1.0 + 0.1*maxDeltaTFact), 1.2);

    const scalar newDeltaT = min(deltaTFact*runTime.deltaTValue(), maxDeltaT);

    // The stability guard (stabilityGuard.H): stop with the last completed
    // step written instead of marching on to a floating-point exception
    if (newDeltaT < minDeltaT)
    {
        stabilityGuardTripped = true;
        Info<< nl << "Stability guard: deltaT " << newDeltaT
            << " s < minDeltaT " << minDeltaT << " s (Courant number "
            << CoNum << ", alpha Courant number " << alphaCoNum
            << "); writing time " << runTime.timeName() << " and stopping"
            << nl << endl;
        runTime.writeAndEnd();
        continue;                   // runTime.run() closes the records
    }

    runTime.setDeltaT(newDeltaT);

    Info<< "deltaT = " << runTime.deltaTValue() << endl;
}
