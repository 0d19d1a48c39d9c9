#!/bin/bash
# Pore-pressure cost on the main job (tutorials/cylinderBottomDisk/axi, as
# it is: dilatant, Macdonald's constants, 12 L/min, steady stop) with
# -gasModel none / Darcy / Forchheimer, and Forchheimer with -dilatancy none
# (the paper's continuum: the cost of the dilatancy model), each run once to
# its steady stop under valgrind's callgrind, which counts the instructions the run
# executes (start-up included): a cost that does not move with this
# machine's speed. Two runs go side by side on the two cores (about 18 min
# for the four). Writes gasCostMain_instructions.csv.
#   gasCostMain.sh [-collect]   (-collect: only read the runs already made)
here=$(cd "${0%/*}" && pwd)
top=$(cd "$here/../.." && pwd)
[ -n "${WM_PROJECT_DIR:-}" ] || . "$top/etc/bashrc"
runs=$top/run/timeToAnswer/gasCostMain
out=$here/gasCostMain_instructions.csv
models="none Darcy Forchheimer noDilatancy"
run_one() {
    local m=$1 c=$runs/$1 opts="-gasModel $1"
    [ "$m" = noDilatancy ] && opts="-dilatancy none"
    rm -rf "$c"; cp -r "$top/tutorials/cylinderBottomDisk/axi" "$c"
    (cd "$c" && ./Allclean > /dev/null 2>&1 && ./Allrun -prepare $opts > log.prepare 2>&1 \
        && valgrind --tool=callgrind --callgrind-out-file=callgrind.out granularDarcyFoam \
           > log.granularDarcyFoam 2> log.valgrind) || echo "gasCostMain: $m failed" 1>&2
}
if [ "${1:-}" != -collect ]
then
    mkdir -p "$runs"
    (run_one none; run_one Darcy) &
    (run_one Forchheimer; run_one noDilatancy)
    wait
fi
echo "variant,steps,instructions,instructions_per_step,Q_kg_s,stop_time_s" > "$out"
for m in $models
do
    /usr/bin/python3 - "$runs/$m" "$m" >> "$out" <<'PY'
import re, sys
c, m = sys.argv[1:3]
log = open(c + "/log.granularDarcyFoam").read()
steps = len(re.findall(r"^Time = ", log, flags=re.M))
ir = [int(l.split()[1]) for l in open(c + "/callgrind.out") if l.startswith("summary:")][0]
q = re.findall(r"^ +Q +([0-9.e+-]+) kg/s", log, flags=re.M)
t = re.findall(r"^Time = ([0-9.e+-]+)", log, flags=re.M)
print(f"{m},{steps},{ir},{ir//steps},{q[0] if q else ''},{t[-1] if t else ''}")
PY
done
cat "$out"
