#!/bin/bash
#------------------------------------------------------------------------------
# Continue a probe's written state at another time step (issue 24, "The
# steady state and the time step"): does the steady Q follow the step
# (the scheme's steady state depends on deltaT) or stay (the history)?
#
#   validation/formulations/swap.sh NAME PROBE TIME MAXCO END [-set FILE ENTRY=VALUE]...
#
# copies runs/probe-PROBE/TIME (with its constant and system) into
# runs/swap-NAME, sets maxCo MAXCO, endTime END and the steady stop off,
# applies the -set edits (foamDictionary -set, or -add for a new entry),
# runs granularDarcyFoam from TIME and prints the mean Q_i [g/s] over 5 ms
# windows ending at TIME + 5, 10, ... ms.
#   swap.sh report NAME...   the same table for runs already made
#
# The runs of the README ("The steady state and the time step"), from
# probes.sh tight-co0.2 and tight-co0.025 (b 0.8):
#   F=system/fvSolution G=constant/granularProperties
#   OLD="-set $F PIMPLE/rhieChowCourant=0 -set $G 'PailhaPouliquenCoeffs={ b 0.8; implicitRateForm target; }'"
#   swap.sh C1 tight-co0.2 0.05 0.2 0.085 $OLD;   swap.sh S1 tight-co0.2 0.05 0.025 0.085 $OLD
#   swap.sh S2 tight-co0.025 0.05 0.2 0.085 $OLD
#   swap.sh B1 tight-co0.2 0.05 0.025 0.075 -set $F PIMPLE/rhieChowCourant=0.2 -set $G 'PailhaPouliquenCoeffs={ b 0.8; implicitRateForm target; }'
#   swap.sh E1 (E0) tight-co0.2 0.05 0.025 (0.2) 0.075 -set $F PIMPLE/rhieChowCourant=0.2 -set $G 'PailhaPouliquenCoeffs={ b 0.8; implicitRate no; }'
#   swap.sh L1 (L0) tight-co0.2 0.05 0.025 (0.2) 0.075 -set $F PIMPLE/rhieChowCourant=0.2 -set $G 'PailhaPouliquenCoeffs={ b 0.8; }'
#------------------------------------------------------------------------------
here=$(cd "${0%/*}" && pwd)
top=$(cd "$here/../.." && pwd)
. "$top/etc/bashrc"
runs=$here/runs

qtable()
{
    /usr/bin/python3 - "$runs" "$@" <<'PY'
import glob, os, sys
import numpy as np
runs = sys.argv[1]
for name in sys.argv[2:]:
    case = os.path.join(runs, "swap-" + name)
    fs = glob.glob(os.path.join(case, "postProcessing", "orificeMassFlow",
                                "*", "orificeMassFlow.dat"))
    if not fs:
        print("%-28s not run" % name)
        continue
    a = np.vstack([np.loadtxt(f, comments="#", ndmin=2) for f in fs])
    t0 = float(open(os.path.join(case, "startTime")).read())
    t, q = a[:, 0], a[:, 1]
    cells = []
    k = 1
    while t0 + 0.005*k <= t.max() + 1e-9:
        m = (t > t0 + 0.005*(k - 1)) & (t <= t0 + 0.005*k)
        cells.append("%.3f" % (1e3*q[m].mean()))
        k += 1
    print("%-28s from %.4f s: %s" % (name, t0, " / ".join(cells)))
PY
}

if [ "$1" = report ]
then
    shift; qtable "$@"; exit
fi
[ $# -ge 5 ] || { sed -n 2,16p "$0"; exit 2; }
name=$1 probe=$2 time=$3 co=$4 end=$5; shift 5
src=$runs/probe-$probe
[ -d "$src/$time" ] || { echo "swap.sh: no $src/$time (run probes.sh $probe)" 1>&2; exit 2; }
case=$runs/swap-$name
rm -rf "$case"; mkdir -p "$case"
cp -r "$src/$time" "$src/constant" "$src/system" "$case/"
echo "$time" > "$case/startTime"
(
    cd "$case" || exit 1
    sed -i "s/^maxCo .*/maxCo            $co;/; s/^endTime .*/endTime          $end;/; s/^writeInterval .*/writeInterval    0.005;/; s/^steadyStop .*/steadyStop { enabled no; }/" system/siloParameters
    while [ $# -gt 0 ]
    do
        [ "$1" = -set ] || { echo "swap.sh: unknown option $1" 1>&2; exit 2; }
        w=$3
        foamDictionary -entry "${w%%=*}" -set "${w#*=}" "$2" > /dev/null 2>&1 \
            || foamDictionary -entry "${w%%=*}" -add "${w#*=}" "$2" > /dev/null || exit 1
        shift 3
    done
    granularDarcyFoam > log.granularDarcyFoam 2>&1
) || exit 1
qtable "$name"
