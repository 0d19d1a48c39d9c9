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
import csv, os, re, shutil, subprocess, sys, time
from concurrent.futures import ThreadPoolExecutor
here = os.path.dirname(os.path.abspath(__file__))
top = os.path.abspath(os.path.join(here, "..", ".."))
runs = os.path.join(here, "runs")
tuts = {"row1": os.path.join(top, "tutorials", "cylinderBottomDisk", "3D"),
        "row2": os.path.join(top, "tutorials", "cylinderLateralDisk"),
        "row3": os.path.join(top, "tutorials", "cylinderLateralSlot"),
        "axi": os.path.join(top, "tutorials", "cylinderBottomDisk", "axi")}

def sub(path, pat, rep):
    s = open(path).read()
    if not re.search(pat, s, flags=re.M):
        raise RuntimeError(f"{pat} not in {path}")
    open(path, "w").write(re.sub(pat, rep, s, count=1, flags=re.M))

def run(name, row, qlpm, dx, refine, gas="Forchheimer", endTime=0.1, parallel=False):
    c = os.path.join(runs, name)
    shutil.rmtree(c, ignore_errors=True)
    shutil.copytree(tuts[row], c)
    subprocess.run(["./Allclean"], cwd=c, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    q = qlpm/6e4
    sub(os.path.join(c, "constant/gasProperties"), r"^gasModel\s+\w+;", f"gasModel {gas};")
    sub(os.path.join(c, "0.orig/pf"), r"Qair\s+constant\s+[0-9.e-]+;", f"Qair constant {q};")
    sub(os.path.join(c, "system/controlDict"), r"Qair\s+2e-4;", f"Qair {q};")
    cmd = ["/usr/bin/time", "-f", "maxRSS %M", "./Allrun", "-dx", str(dx)] \
        + (["-refine", str(refine)] if refine else []) \
        + ["-endTime", str(endTime)] + (["-parallel"] if parallel else [])
    t0 = time.time()
    r = subprocess.run(cmd, cwd=c, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    wall = time.time() - t0
    res = dict(name=name, row=row, Qair_lpm=qlpm, dx=dx, refine=refine, gas=gas,
               ranks=2 if parallel else 1, rc=r.returncode, wall=round(wall, 1))
    sf = os.path.join(c, "postProcessing/orificeMassFlow/0/steadyFlow.dat")
    if os.path.exists(sf):
        kv = dict(l.split()[:2] for l in open(sf) if l.strip() and not l.startswith("#"))
        for k in ("found", "Q", "QHalvesDiff", "QModel", "Q0Model", "QModelDiff"):
            res[k] = kv.get(k, "")
    log = os.path.join(c, "log.granularDarcyFoam")
    if os.path.exists(log):
        txt = open(log).read()
        res["steps"] = len(re.findall(r"^Time = ", txt, flags=re.M))
        m = re.findall(r"ExecutionTime = ([0-9.]+) s", txt)
        res["cpu"] = m[-1] if m else ""
        m = re.findall(r"Re_p ([0-9.e+-]+), inertial/viscous drag ([0-9.e+-]+)", txt)
        if m:
            res["Rep"], res["inertialShare"] = m[-1]
    cm = os.path.join(c, "log.siloMesh.checkMesh")
    if not os.path.exists(cm):
        cm = os.path.join(c, "log.siloMesh")
    if os.path.exists(cm):
        t = open(cm).read()
        m = re.search(r"cells:\s+(\d+)", t); res["cells"] = m.group(1) if m else ""
        m = re.search(r"non-orthogonality Max: ([0-9.]+)", t); res["nonOrthMax"] = m.group(1) if m else ""
    m = re.findall(r"maxRSS (\d+)", r.stderr)
    res["maxRSS_MB"] = round(int(m[-1])/1024, 1) if m else ""
    print(res, flush=True)
    return res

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
out = os.path.join(here, "results.csv")
old = [r for r in csv.DictReader(open(out))] if os.path.exists(out) else []
names = {r["name"] for r in results}
rows = [r for r in old if r["name"] not in names] + results
keys = ["name", "row", "Qair_lpm", "dx", "refine", "gas", "ranks", "rc", "found", "Q", "QHalvesDiff",
        "QModel", "Q0Model", "QModelDiff", "Rep", "inertialShare", "cells", "nonOrthMax", "steps",
        "cpu", "wall", "maxRSS_MB"]
with open(out, "w", newline="") as f:
    w = csv.DictWriter(f, fieldnames=keys, extrasaction="ignore"); w.writeheader()
    for r in rows: w.writerow(r)
print("wrote", out)
