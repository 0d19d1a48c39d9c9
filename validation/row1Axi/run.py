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
import csv, os, re, shutil, subprocess, sys, time
from concurrent.futures import ThreadPoolExecutor
here = os.path.dirname(os.path.abspath(__file__))
top = os.path.abspath(os.path.join(here, "..", ".."))
tut = os.path.join(top, "tutorials", "cylinderBottomDisk", "axi")
runs = os.path.join(here, "runs")

def sub(path, pat, rep):
    s = open(path).read()
    if not re.search(pat, s, flags=re.M):
        raise RuntimeError(f"{pat} not in {path}")
    open(path, "w").write(re.sub(pat, rep, s, count=1, flags=re.M))

def run(name, d, qlpm, dx, gas="Forchheimer", endTime=0.12):
    c = os.path.join(runs, name)
    shutil.rmtree(c, ignore_errors=True)
    shutil.copytree(tut, c)
    subprocess.run(["./Allclean"], cwd=c, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    q = qlpm/6e4
    sub(os.path.join(c, "constant/granularProperties"), r"^d\s+[0-9.e-]+;", f"d {d};")
    sub(os.path.join(c, "constant/gasProperties"), r"^gasModel\s+\w+;", f"gasModel {gas};")
    sub(os.path.join(c, "0.orig/pf"), r"Qair\s+constant\s+[0-9.e-]+;", f"Qair constant {q};")
    sub(os.path.join(c, "system/controlDict"), r"d\s+538e-6;", f"d {d};")
    sub(os.path.join(c, "system/controlDict"), r"Qair\s+2e-4;", f"Qair {q};")
    t0 = time.time()
    r = subprocess.run(["./Allrun", "-dx", str(dx), "-endTime", str(endTime)], cwd=c,
                       stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    wall = time.time() - t0
    res = dict(name=name, d=d, Qair_lpm=qlpm, dx=dx, gas=gas, rc=r.returncode, wall=round(wall, 1))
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
        m = re.findall(r"cells\s+(\d+)", open(os.path.join(c, "log.siloMesh")).read())
        res["cells"] = m[0] if m else ""
    print(res, flush=True)
    return res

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
out = os.path.join(here, "results.csv")
old = [r for r in csv.DictReader(open(out))] if os.path.exists(out) else []
names = {r["name"] for r in results}
rows = [r for r in old if r["name"] not in names] + results
keys = ["name", "d", "Qair_lpm", "dx", "gas", "rc", "found", "Q", "QHalvesDiff", "QModel", "Q0Model",
        "QModelDiff", "Rep", "inertialShare", "cells", "steps", "cpu", "wall"]
with open(out, "w", newline="") as f:
    w = csv.DictWriter(f, fieldnames=keys, extrasaction="ignore"); w.writeheader()
    for r in rows: w.writerow(r)
print("wrote", out)
