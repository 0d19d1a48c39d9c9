// The stability guard (read once, before the time loop).  A run that goes
// unstable shows it first in its time step or its Courant number: either
// the Courant limit drives deltaT down by orders of magnitude within a few
// steps (the explicit dilatancy rate of validation/dilatancy falls from
// 2e-4 to 1e-8 s in 0.02 s of simulated time, then the p_rgh solve fails),
// or the velocity jumps in one step far past the Courant limit.  Then the
// solver writes the state it has reached as <time>.unstable (kept for
// inspection, its fields may already be non-physical), so that the last
// regular write stays the latest time a restart starts from, lets the
// function objects close their records, and stops with a fatal error.
//
//   system/controlDict:
//       minDeltaT    1e-8;  // [s] > 0: trip when the next step would be shorter
//       maxCoRatio   10;    // > 1: trip when a Courant number exceeds
//                           //   maxCoRatio times its limit (maxCo, maxAlphaCo)
const scalar minDeltaT
(
    checkedEntries::getOrDefault
    (
        runTime.controlDict(), "minDeltaT", dimTime, 1e-8,
        checkedEntries::positive()
    ).value()
);
const scalar maxCoRatio
(
    checkedEntries::getOrDefault
    (
        runTime.controlDict(), "maxCoRatio", dimless, 10,
        checkedEntries::range{1, GREAT, true, true}
    ).value()
);
word stabilityGuardReason;
