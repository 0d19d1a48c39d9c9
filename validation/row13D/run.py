#!/usr/bin/python3
"""Full 3D cylinders (siloMesh gmsh route, extruded hexahedra), d = 538 um:
  levels : row 1 (tutorials/cylinderBottomDisk/3D) at 12 L/min, dx/refine
           6/3, 4/2, 3/1.5, 2/1 mm with Forchheimer, and 4/2, 3/1.5 with
           Darcy: speed against accuracy, cost growth with the cell count;
  sweep  : row 1, dx 4/2, Q_air = 0, 6, 24 L/min (12 is in levels): Q
           against Q_air and the effective A in 3D;
  lateral: rows 2 and 3 (tutorials/cylinderLateralDisk, cylinderLateralSlot),
           dx 4/2, Q_air = 0, 6, 12, 24 L/min (Fig. 9);
  axi    : the axisymmetric wedge (tutorials/cylinderBottomDisk/axi) at
           dx 1 and 2 mm, and dx 1 with Darcy, same end time (ratios);
  parallel: row 1 dx 3/1.5 for 0.05 s, serial then 2 MPI ranks, nothing else
           running (the speed-up).
Two runs at a time on the 2 cores (except parallel).  End time 0.1 s (the
steady window starts near 0.01 s), 0.3 s for Q_air = 0 (closed top: the
flow starts only once air comes in through the orifice); q0 reruns just
those three.  Writes results.csv; post.py plots.

    validation/row13D/run.py [levels] [sweep] [lateral] [parallel] [axi] [q0] [q0check] [matrix] [lateralLevels]
"""
import os, sys
from concurrent.futures import ThreadPoolExecutor
here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(here, "..", "lib"))
from tutorialRuns import run_tutorial, merge_csv
top = os.path.abspath(os.path.join(here, "..", ".."))
runs = os.path.join(here, "runs")
tuts = {"row1": os.path.join(top, "tutorials", "cylinderBottomDisk", "3D"),
        "row2": os.path.join(top, "tutorials", "cylinderLateralDisk"),
        "row3": os.path.join(top, "tutorials", "cylinderLateralSlot"),
        "axi": os.path.join(top, "tutorials", "cylinderBottomDisk", "axi")}

def run(name, row, qlpm, dx, refine, gas="Forchheimer", endTime=0.1, parallel=False):
    q = qlpm/6e4
    silo = ["-gasModel", gas, "-Qair", q]               # siloCase options
    args = ["-dx", str(dx)] + (["-refine", str(refine)] if refine else []) \
        + ["-endTime", str(endTime)] + (["-parallel"] if parallel else [])
    return run_tutorial(tuts[row], os.path.join(runs, name), silo, args,
                        dict(name=name, row=row, Qair_lpm=qlpm, dx=dx, refine=refine, gas=gas,
                             ranks=2 if parallel else 1))

want = sys.argv[1:] or ["levels", "sweep", "lateral", "parallel"]
jobs = []
if "levels" in want:
    jobs += [("row1-dx2", "row1", 12, 2, 1), ("row1-dx3", "row1", 12, 3, 1.5),
             ("row1-dx4", "row1", 12, 4, 2), ("row1-dx6", "row1", 12, 6, 3),
             ("row1-dx4-Darcy", "row1", 12, 4, 2, "Darcy"),
             ("row1-dx3-Darcy", "row1", 12, 3, 1.5, "Darcy")]
if "axi" in want:
    # the axisymmetric wedge at the same end time, for ratios from one run
    jobs += [("axi-dx1", "axi", 12, 1, None), ("axi-dx2", "axi", 12, 2, None),
             ("axi-dx1-Darcy", "axi", 12, 1, None, "Darcy")]
# Q_air = 0 with the top closed starts slowly (the air has to come in
# through the orifice against the grains): those runs go to 0.3 s
T = lambda q: 0.3 if q == 0 else 0.1
if "sweep" in want:
    jobs += [(f"row1-dx4-q{q}", "row1", q, 4, 2, "Forchheimer", T(q)) for q in (0, 6, 24)]
if "lateral" in want:
    jobs += [(f"{row}-dx4-q{q}", row, q, 4, 2, "Forchheimer", T(q))
             for row in ("row2", "row3") for q in (0, 6, 12, 24)]
if "q0" in want and "sweep" not in want and "lateral" not in want:
    jobs += [(f"{row}-dx4-q0", row, 0, 4, 2, "Forchheimer", 0.3) for row in ("row1", "row2", "row3")]
if "matrix" in want:
    # the rest of the 3 levels x (3D, axi) x (Darcy, Forchheimer) matrix
    jobs += [("row1-dx2-Darcy", "row1", 12, 2, 1, "Darcy"), ("axi-dx0.5", "axi", 12, 0.5, None),
             ("axi-dx0.5-Darcy", "axi", 12, 0.5, None, "Darcy"),
             ("row1-dx6-Darcy", "row1", 12, 6, 3, "Darcy"), ("axi-dx2-Darcy", "axi", 12, 2, None, "Darcy")]
if "lateralLevels" in want:
    # mesh check for the lateral rows at 12 L/min
    jobs += [(f"{row}-dx3-q12", row, 12, 3, 1.5) for row in ("row2", "row3")]
if "q0check" in want:
    # is the 3D/axi gap at Q_air = 0 a resolution effect?
    jobs += [("row1-dx3-q0", "row1", 0, 3, 1.5, "Forchheimer", 0.3),
             ("axi-dx1-q0", "axi", 0, 1, None, "Forchheimer", 0.3)]
os.makedirs(runs, exist_ok=True)
results = []
if jobs:
    with ThreadPoolExecutor(max_workers=2) as ex:
        results = list(ex.map(lambda j: run(*j), jobs))
if "parallel" in want:
    results.append(run("par-serial", "row1", 12, 3, 1.5, endTime=0.05))
    results.append(run("par-2ranks", "row1", 12, 3, 1.5, endTime=0.05, parallel=True))
keys = ["name", "row", "Qair_lpm", "dx", "refine", "gas", "ranks", "rc", "found", "Q", "QHalvesDiff",
        "QModel", "Q0Model", "QModelDiff", "Rep", "inertialShare", "cells", "nonOrthMax", "steps",
        "cpu", "wall", "maxRSS_MB"]
merge_csv(os.path.join(here, "results.csv"), results, keys)
