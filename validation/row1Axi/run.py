#!/usr/bin/python3
"""Row 1 of Table I (cylinder L 60, D 10 mm) with the axisymmetric wedge of
tutorials/cylinderBottomDisk/axi:
  sweep : Q against Q_air for d = 190, 538, 1129 um (Fig. 2c / 7a of the
          paper), Forchheimer, dx 1 mm;
  levels: d 538 um at 12 L/min, dx 2, 1, 0.5 mm (Forchheimer) and dx 1 mm
          Darcy: speed against accuracy.
Two runs at a time on the 2 cores.  Writes results.csv; post.py plots.

    validation/row1Axi/run.py [sweep] [levels]
"""
import os, sys
from concurrent.futures import ThreadPoolExecutor
here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(here, "..", "lib"))
from tutorialRuns import run_tutorial, merge_csv
top = os.path.abspath(os.path.join(here, "..", ".."))
tut = os.path.join(top, "tutorials", "cylinderBottomDisk", "axi")
runs = os.path.join(here, "runs")

def run(name, d, qlpm, dx, gas="Forchheimer", endTime=0.12):
    q = qlpm/6e4
    silo = ["-d", d, "-gasModel", gas, "-Qair", q]      # siloCase options
    return run_tutorial(tut, os.path.join(runs, name), silo,
                        ["-dx", str(dx), "-endTime", str(endTime)],
                        dict(name=name, d=d, Qair_lpm=qlpm, dx=dx, gas=gas))

jobs = []
want = sys.argv[1:] or ["sweep", "levels"]
if "sweep" in want:
    for d in (190e-6, 538e-6, 1129e-6):
        for q in (0, 6, 12, 24):
            jobs.append((f"sweep-d{int(d*1e6)}-q{q}", d, q, 1))
if "levels" in want:
    jobs += [("level-dx2", 538e-6, 12, 2), ("level-dx0.5", 538e-6, 12, 0.5),
             ("level-dx1-Darcy", 538e-6, 12, 1, "Darcy")]
os.makedirs(runs, exist_ok=True)
with ThreadPoolExecutor(max_workers=2) as ex:
    results = list(ex.map(lambda j: run(*j), jobs))
keys = ["name", "d", "Qair_lpm", "dx", "gas", "rc", "found", "Q", "QHalvesDiff", "QModel", "Q0Model",
        "QModelDiff", "Rep", "inertialShare", "cells", "steps", "cpu", "wall"]
merge_csv(os.path.join(here, "results.csv"), results, keys)
