# Shell helpers of the tests that run granularDarcyFoam on copies of
# tests/silo2D/case (sourced by tests/silo2D/run and tests/dilatancy/run;
# $work is the test's scratch folder).
#   solve NAME [SUFFIX]    run the solver in $work/NAME, log.granularDarcyFoam[SUFFIX]
#   stopRestart NAME       run $work/NAME to 0.1 s, then restart it to 0.2 s
#                          (controlDict endTime 0.2 in the template), logs .1 and .2
solve() { (cd "$work/$1" && granularDarcyFoam > "log.granularDarcyFoam${2:-}" 2>&1); }

stopRestart() {
    (
        cd "$work/$1" && sed -i 's/endTime 0.2;/endTime 0.1;/' system/controlDict \
        && granularDarcyFoam > log.granularDarcyFoam.1 2>&1 \
        && sed -i 's/endTime 0.1;/endTime 0.2;/' system/controlDict \
        && granularDarcyFoam > log.granularDarcyFoam.2 2>&1
    )
}
