#!/bin/bash
# Cost of the pore-pressure solve: the tests/silo2D silo (1000 cells,
# d = 538 um, Qair 5e-6 m3/s through the 1 mm slice), 0.2 s, with gasModel
# none / Darcy / Forchheimer, run one after the other.  Writes results.csv.
here=$(cd "${0%/*}" && pwd)
[ -n "${WM_PROJECT_DIR:-}" ] || . "$here/../../etc/bashrc"
export PYTHONPATH=$here/../../python${PYTHONPATH:+:$PYTHONPATH}
rm -rf "$here/runs"; mkdir -p "$here/runs"
echo "gasModel,steps,wall_s,cpu_s,Q_kg_s_m,picard_mean,picard_max,pf_share" > "$here/results.csv"
for m in none Darcy Forchheimer
do
    c=$here/runs/$m
    cp -r "$here/../../tests/silo2D/case" "$c"
    cd "$c" || exit 1
    cp -r 0.orig 0
    sed -i "s/gasModel none;/gasModel $m;/" constant/gasProperties
    sed -i "s/^d 0.5e-3;/d 538e-6;/" constant/granularProperties
    sed -i "s/Qair constant 0;/Qair constant 5e-6;/" 0/pf
    blockMesh > log.blockMesh 2>&1; setFields > log.setFields 2>&1
    t0=$(date +%s.%N)
    granularDarcyFoam > log.granularDarcyFoam 2>&1
    t1=$(date +%s.%N)
    /usr/bin/python3 - "$m" "$t0" "$t1" >> "$here/results.csv" <<'PY'
import re, sys
m, t0, t1 = sys.argv[1], float(sys.argv[2]), float(sys.argv[3])
log = open("log.granularDarcyFoam").read()
steps = len(re.findall(r"^Time = ", log, flags=re.M))
cpu = float(re.findall(r"ExecutionTime = ([0-9.e+-]+) s", log)[-1])
from gdf import records   # on PYTHONPATH from etc/bashrc
Q = records.read_steady(".", numbers=False)["Q"]
it = [int(x) for x in re.findall(r"Forchheimer\): ([0-9]+) Picard", log)]
# pf share: count of linear pf solves against the two momentum + one pressure solve per step
npf = len(re.findall(r"Solving for pf", log))
print(f"{m},{steps},{t1-t0:.2f},{cpu:.2f},{Q},{(sum(it)/len(it)) if it else ''},{max(it) if it else ''},{npf/steps if steps else 0:.2f}")
PY
    cd "$here" || exit 1
done
cat "$here/results.csv"
