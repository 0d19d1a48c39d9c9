#!/usr/bin/python3
"""Where methods fail: a stability map of granularDarcyFoam on the small 2D
silo of tests/silo2D (40 x 100 mm, D = 8 mm, d = 0.5 mm, open top).

Each run changes one setting of the base case and records: exit status,
steady window (orificeMassFlow), Q, spread, mass balance, grains through
the top, max alpha, time steps, wall time.  Results: results.csv,
stability.png, and the table printed for README.md.

    validation/stabilityMap/run.py            # all studies
    validation/stabilityMap/run.py etaMax     # one study
"""
import csv, os, re, shutil, subprocess, sys, time
import numpy as np
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)),
                                "..", "..", "python"))
from gdf import records  # noqa: E402

here = os.path.dirname(os.path.abspath(__file__))
top = os.path.abspath(os.path.join(here, "..", ".."))
base = os.path.join(top, "tests", "silo2D", "case")
runs = os.path.join(here, "runs")
rhoScale = 1500*np.sqrt(9.81*0.04**3)   # rho_b sqrt(g L^3) [Pa s], L = 40 mm

def sub(path, pattern, repl):
    s = open(path).read()
    if not re.search(pattern, s, flags=re.M):
        raise RuntimeError(f"{pattern} not found in {path}")
    s2 = re.sub(pattern, repl, s, count=1, flags=re.M)
    open(path, "w").write(s2)

def blockmesh_refine(case, f):
    p = os.path.join(case, "system/blockMeshDict")
    s = open(p).read()
    s = s.replace("(8 1 50)", f"({8*f} 1 {50*f})").replace("(4 1 50)", f"({4*f} 1 {50*f})")
    open(p, "w").write(s)

def run(name, edits, endTime=0.2, refine=1, timeout=600):
    case = os.path.join(runs, name)
    shutil.rmtree(case, ignore_errors=True)
    shutil.copytree(base, case)
    shutil.copytree(os.path.join(case, "0.orig"), os.path.join(case, "0"))
    edits = [(("0/pf" if f == "0.orig/pf" else f), p, r) for f, p, r in edits]
    if refine > 1:
        blockmesh_refine(case, refine)
    sub(os.path.join(case, "system/controlDict"), r"endTime [0-9.e-]+;", f"endTime {endTime};")
    for f, pat, rep in edits:
        sub(os.path.join(case, f), pat, rep)
    for app in ("blockMesh", "setFields"):
        subprocess.run([app], cwd=case, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, check=True)
    t0 = time.time()
    with open(os.path.join(case, "log.granularDarcyFoam"), "w") as log:
        try:
            rc = subprocess.run(["granularDarcyFoam"], cwd=case, stdout=log, stderr=subprocess.STDOUT,
                                timeout=timeout).returncode
        except subprocess.TimeoutExpired:
            rc = "timeout"
    wall = time.time() - t0
    logtxt = open(os.path.join(case, "log.granularDarcyFoam")).read()
    nsteps = len(re.findall(r"^Time = ", logtxt, flags=re.M))
    amax = max([float(x) for x in re.findall(r"max ([0-9.e+-]+)\n", logtxt)] or [float("nan")])
    res = dict(name=name, rc=rc, wall=round(wall, 1), steps=nsteps, alphaMax=amax)
    r = records.read_flow(case)
    if r is not None:
        res.update(tEnd=r[-1, 0], balance=np.abs(r[:, 4]).max(), topOut=np.abs(r[:, 5]).max(),
                   QiMax=r[:, 1].max(), QiMin=r[:, 1].min())
    d = records.read_steady(case, numbers=False)
    if d is not None:
        res["steady"] = d.get("found")
        if d.get("found") == "yes":
            res.update(Q=float(d["Q"]), halves=float(d["QHalvesDiff"]), Qstd=float(d["QStd"]))
    it = [int(x) for x in re.findall(r"Forchheimer\): ([0-9]+) Picard", logtxt)]
    if it:
        res["picardMax"] = max(it)
        res["picardMean"] = round(float(np.mean(it)), 1)
        res["picardWarn"] = logtxt.count("Forchheimer iterations did not converge")
    rep = re.findall(r"Re_p ([0-9.e+-]+), inertial/viscous drag ([0-9.e+-]+)", logtxt)
    if rep:
        res["Rep"], res["inertialShare"] = float(rep[-1][0]), float(rep[-1][1])
    m = re.findall(r"ill-posed share of the granular region ([0-9.e+-]+)", logtxt)
    if m:
        res["illPosed"] = float(m[-1])
    ok = rc == 0 and res.get("steady") == "yes" and abs(res.get("halves", 1)) < 0.05 \
        and res.get("topOut", 1) < 1e-9
    res["verdict"] = "stable plateau" if ok else ("failed" if rc != 0 else "no plateau")
    print(name, {k: v for k, v in res.items() if k != "name"}, flush=True)
    return res

GP, FS, CD = "constant/granularProperties", "system/fvSolution", "system/controlDict"
studies = {
    "coupling": [
        ("projection (default)", []),
        ("PISO 1/A, nCorrectors 2", [(FS, r"nCorrectors 1;", "nCorrectors 2; pressureCoupling PISO;")]),
    ],
    "etaMax": [(f"etaMax {k:g} rho sqrt(gL3)", [(GP, r"^etaMax [0-9.e+-]+;", f"etaMax {k*rhoScale:.6g};")])
               for k in (0.01, 0.1, 1, 10, 100, 1000, 10000)],
    "Courant": [(f"maxCo {c:g}", [(CD, r"maxCo [0-9.]+; maxAlphaCo [0-9.]+;", f"maxCo {c}; maxAlphaCo {c};")])
                for c in (0.1, 0.2, 0.5, 1, 2)],
    "transpose": [("transposeStabilisation 0", [(FS, r"transposeStabilisation 1;", "transposeStabilisation 0;")])],
    "rheology": [(f"{law}, dx {2/r:g} mm", [(GP, r"granularViscosityModel muI;", f"granularViscosityModel {law};"),
                                            (GP, r"muICoeffs", f"{law}Coeffs")] if law != "muI" else [], r)
                 for r in (1, 2, 4) for law in ("muI", "BarkerGray")],
    # Forchheimer at high particle Reynolds number, the smallest and largest
    # beads of the paper, the highest air flow: Qair through the 1 mm slice
    # of 2e-5 m3/s is ~ 50 L/min scaled to a 60 mm silo's section per mm
    "gas": [(f"Forchheimer d {d*1e6:g} um, Qair {q:g}",
             [("constant/gasProperties", r"gasModel none;", "gasModel Forchheimer;"),
              ("0/pf", r"Qair constant 0;", f"Qair constant {q};"),
              (GP, r"^d 0.5e-3;", f"d {d};")])
            for d in (124e-6, 1347e-6) for q in (0, 5e-6, 2e-5)],
}

want = sys.argv[1:] or list(studies)
os.makedirs(runs, exist_ok=True)
out = os.path.join(here, "results.csv")
rows = []
if os.path.exists(out):
    rows = [r for r in csv.DictReader(open(out)) if r["study"] not in want]
for st in want:
    for item in studies[st]:
        label, edits = item[0], item[1]
        refine = item[2] if len(item) > 2 else 1
        res = run(f"{st}-{len(rows)}", edits, refine=refine)
        res["study"], res["setting"] = st, label
        rows.append(res)
keys = ["study", "setting", "verdict", "Q", "halves", "Qstd", "QiMax", "QiMin", "balance", "topOut",
        "alphaMax", "illPosed", "picardMax", "picardMean", "picardWarn", "Rep", "inertialShare",
        "steps", "wall", "rc", "tEnd", "steady", "name"]
with open(out, "w", newline="") as f:
    w = csv.DictWriter(f, fieldnames=keys, extrasaction="ignore")
    w.writeheader()
    for r in rows:
        w.writerow(r)
print("wrote", out)
