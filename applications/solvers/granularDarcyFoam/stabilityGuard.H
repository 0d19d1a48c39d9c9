// The stability guard (read once, before the time loop).  A run that goes
// unstable shows it first in its time step: the Courant limit drives deltaT
// down by orders of magnitude within a few steps (the explicit dilatancy
// rate of validation/dilatancy falls from 2e-4 to 1e-9 s in 0.014 s of
// simulated time, then the p_rgh solve fails).  When the new deltaT falls
// below minDeltaT the solver writes the last completed time step (its
// fields are still finite), lets the function objects close their records,
// and stops with a fatal error that says so.
//
//   system/controlDict:  minDeltaT 1e-8;   // [s], > 0 (default 1e-8)
const scalar minDeltaT
(
    checkedEntries::getOrDefault
    (
        runTime.controlDict(), "minDeltaT", dimTime, 1e-8,
        checkedEntries::positive()
    ).value()
);
bool stabilityGuardTripped = false;
