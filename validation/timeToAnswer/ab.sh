#!/bin/bash
# A/B timing of two solver executables on one tutorial, alternating runs on
# the same case (the machine's load drifts less between neighbours):
#
#   validation/timeToAnswer/ab.sh EXE_A EXE_B [TUTORIAL] [N] [END_TIME]
#
# e.g. with the solver of an earlier commit built as granularDarcyFoamOld:
#   git archive <commit> applications/solvers/granularDarcyFoam | tar -x -C /tmp/old
#   (cd /tmp/old/applications/solvers/granularDarcyFoam &&
#    sed -i 's/granularDarcyFoam$/granularDarcyFoamOld/' Make/files && wmake)
#   validation/timeToAnswer/ab.sh granularDarcyFoamOld granularDarcyFoam
#
# Runs TUTORIAL (default tutorials/cylinderBottomDisk/axi) made by its
# Allrun -prepare to END_TIME (default 0.05 s) without the steady stop, N
# times each (default 3), and prints every run's solver CPU (ExecutionTime),
# the medians and their ratio, and whether the two records of Q_i agree.
set -u
a=${1:?EXE_A} b=${2:?EXE_B}
top=$(cd "${0%/*}/../.." && pwd)
tut=${3:-$top/tutorials/cylinderBottomDisk/axi} n=${4:-3} end=${5:-0.05}
[ -n "${WM_PROJECT_DIR:-}" ] || . "$top/etc/bashrc"
work=$(mktemp -d /tmp/gdf-ab.XXXXXX)
cp -r "$tut" "$work/case" && cd "$work/case" || exit 1
./Allclean > /dev/null 2>&1
./Allrun -prepare -endTime "$end" > log.prepare 2>&1 || { echo "Allrun -prepare failed"; exit 1; }
sed -i '/^[ \t]*steadyStop[ \t]*{[^}]*}/d' system/controlDict
for exe in "$a" "$b"; do rm -rf "$work/$exe"; cp -r "$work/case" "$work/$exe"; done
declare -A cpu
for i in $(seq "$n"); do
    for exe in "$a" "$b"; do
        ( cd "$work/$exe" && rm -rf postProcessing [1-9]* 0.[0-9]* && "$exe" > log.run 2>&1 ) \
            || { echo "$exe failed (see $work/$exe/log.run)"; exit 1; }
        c=$(grep -o "ExecutionTime = [0-9.]*" "$work/$exe/log.run" | tail -1 | awk '{print $3}')
        cpu[$exe]="${cpu[$exe]:-} $c"
        echo "run $i $exe: CPU $c s"
    done
done
med() { tr ' ' '\n' | grep . | sort -g | awk '{v[NR]=$1} END{print (NR%2)? v[(NR+1)/2] : (v[NR/2]+v[NR/2+1])/2}'; }
ma=$(echo ${cpu[$a]} | med) mb=$(echo ${cpu[$b]} | med)
echo "median CPU: $a $ma s, $b $mb s, ratio $a/$b $(awk -v x="$ma" -v y="$mb" 'BEGIN{printf "%.3f", x/y}')"
fa=$work/$a/postProcessing/orificeMassFlow/0/orificeMassFlow.dat
fb=$work/$b/postProcessing/orificeMassFlow/0/orificeMassFlow.dat
cmp -s "$fa" "$fb" && echo "Q_i records identical" || echo "Q_i records differ"
rm -rf "$work"
