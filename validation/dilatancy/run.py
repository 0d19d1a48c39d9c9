#!/usr/bin/python3
"""Dilatancy against the experiments: copies of the Table I
tutorials with dilatancyModel PailhaPouliquen, against the paper's fitted
analytical model (Eq. 1 for an open top, Eq. 23 otherwise).

    validation/dilatancy/run.py GROUP ...      (groups below; default all)

  calib  : row 1 axi, d 538 um, top open, no air: K = 4, 7, 8, 16 (and K 7
           with the lag tau 2e-3 s): the sensitivity to K (the runs use
           K = 4 from Pailha and Pouliquen 2009; nothing is calibrated)
  row1   : row 1 axi, d 538 um: open top; closed top without air; Q_air
           6, 12, 24 L/min; d 190 and 1129 um at 12 L/min
  none   : the same row 1 points without dilatancy (today's continuum)
  rows   : rows 2-5 at 12 L/min (boxes also at their tutorial 2 L/min),
           default tutorial meshes, and row 1 in 3D
  gas    : row 1 at 24 L/min without the pore-gas source, and with tau 3 ms
  calibb : row 1, d 538 um, open top: b = 0.6, 1, 1.5 (lag 3 ms): the
           calibration of b, the coefficient Q depends on
  pred   : every point again with the calibrated b (B_CAL)
  mac3D  : the row 1 points (d 538 um) in 3D, Macdonald's constants
  macmesh: the mesh study (axi dx 2, 0.5 mm; 3D 6/3, 3/1.5 mm) with them
  macmesh2: the open top and 24 L/min on axi dx 2 and 0.5 mm with them
  macmeshns: 12 L/min on the three axi meshes without the pore-gas source
  mac    : the pred points with Macdonald et al.'s (1979) permeability
           constants for smooth spheres (ErgunCoeffs A 180, B 1.8)
  nl     : row 1 at 12 L/min on the axi dx 2 / 1 / 0.5 mm meshes with the
           I of the rate law filtered over l = 0.5, 1, 2 mm (nonlocalLength)
  nlcal  : l = 2 mm: the open top at b 0.7, 1, 1.4 (the calibration of b)
  nlmesh : l = 2 mm, b 1.1: open top, 12 and 24 L/min on the three axi meshes
  ksens  : K = 1, 2, 16 at b 0.7: open top, 12 and 24 L/min (axi dx 1 mm)
  kmesh  : K = 1 at 12 L/min on the axi dx 2 and 0.5 mm meshes
  mesh3Dfine: row 1 in 3D on dx/refine 2/1 mm: open top, 6, 12, 24 L/min
  dmesh  : d 190 / 1129 um at 12 L/min on axi dx 2 and 0.5 mm; Beverloo D 15
           and 20 mm on dx 2 mm
  rowmesh: rows 2-5 at 12 L/min on a finer and a coarser mesh
  bulkperm: the gas sees the bulk packing (localPermeability no): row 1
           open top, 6, 12, 24 L/min, and 12 L/min on dx 2 and 0.5 mm
  ncal   : phi_eq = phib/(1 + (b I)^2) (n 2): the open top at b 1, 1.4, 1.5, 2
  nrows  : n 2, b 1.4: rows 2-5, row 1 in 3D, d 190 and 1129 um at 12 L/min
  n3     : n 3: the open top at b 1.2, 1.5, 1.8; 12 and 24 L/min at b N3B
  npred  : n 2 with b NB: 12 and 24 L/min, 12 L/min on dx 2 and 0.5 mm
  n15more: n 1.5, b 1.1: the other row 1 points in 3D; open top, 12 and 24
           L/min on the axi dx 2 and 0.5 mm meshes
  nbev   : Beverloo D 15 and 20 mm (top open) for n 1 / 1.5 / 2 at their
           calibrated b, Macdonald's constants
  wperm  : diagnosis: the gas sees a share w 0.6 / 0.8 of the dilation
           (permeabilityDilation), row 1 axi open / closed / 6 / 12 / 24 L/min
  wpermrows: the same on rows 2-5 and row 1 3D at 12 L/min, w WPERM (0.8)
  outlet : the falling jet below the orifice (siloMesh -outlet OUTLET mm,
           default 10): row 1 axi open / closed / 6 / 12 / 24 L/min at b
           OUTLETB (0.54); outletmesh: open, 12, 24 L/min on dx 2, 0.5 mm;
           outletrows: rows 3-5 and row 1 3D at 12 L/min and open top;
           outletmore: d 190 / 1129 um, Beverloo D 15 / 20, depth 5 / 20
  tension: grains that cannot carry tension (tensionViscosity ZETA, 0.1 Pa
           s) with the outlet column: open / 12 / 24 L/min on TENSIONDX
           (2,1,0.5) mm, b OUTLETB (0.54); tensionrows: rows 3-5 and row 1
           3D at 12 L/min and open top, d 190 / 1129 um, Beverloo D 15 /
           20, the closed top and 6 L/min
  n15    : n 1.5: the open top at b 0.9, 1.0, 1.1; at b N15B the closed top,
           6 / 12 / 24 L/min, rows 2-5, row 1 in 3D, d 190 and 1129 um
  kcal   : b recalibrated on the open top for K = 1 and 2
  kpred  : 12 and 24 L/min for K:b pairs (KB="1:1.2,2:0.9")
  gap    : rows 4 and 5 without air with 4 and 5 cells across the 3.5 mm
           gap (refine 1 and 0.7 mm; the tutorials have 3), b 0.7 and none
  mesh   : row 1 at 12 L/min, b 0.7, axi dx 2 and 0.5 mm (default 1)
  meshnone : the same three axi meshes without dilatancy, today's numerics
  open   : rows 2-5 and row 1 in 3D with the top open and no air, b 0.7
           and none: against Eq. (1)/(24) alone, which Table I fits without
           air (no xi_phi, no gas model)
  mesh3D : row 1 in 3D at 12 L/min, b 0.7: dx/refine 6/3 and 3/1.5 mm
           (default 4/2)
  tau3   : the row 1 and rows 2-5 points again with the lag tau = 3 ms
  sens   : sensitivity of row 1 (12 L/min) to phiMin, b and the lag tau
  bev3D  : the same on the 3D tutorial's mesh, D 15 and 20 mm, b 0.7 and none
  bev    : Beverloo, row 1 axi, d 538 um, top open, no air: D = 10, 15,
           20 mm, b 0.7 and without dilatancy (D 10 with b 0.7 is
           pred-row1-open)

JOBS runs at a time (default 2); ONLY=name,name picks runs.  Writes results.csv; post.py tabulates
and plots.  Every run's case stays in runs/NAME (git-ignored).
"""
import os, sys
from concurrent.futures import ThreadPoolExecutor
here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(here, "..", "lib"))
from tutorialRuns import run_tutorial, merge_csv
top = os.path.abspath(os.path.join(here, "..", ".."))
tuts = os.path.join(top, "tutorials")
runs = os.path.join(here, "runs")

MACDONALD = "A=180,B=1.8"   # Macdonald et al. 1979, smooth spheres
K_CAL = float(os.environ.get("K_CAL", "4"))   # K of the runs (Pailha and Pouliquen 2009)
# the outlet-column and tension probes: the column's depth [mm], b (0.54:
# recalibrated on the open top with the column), tensionViscosity [Pa s]
depth = os.environ.get("OUTLET", "10")
ob = float(os.environ.get("OUTLETB", "0.54"))
z = float(os.environ.get("ZETA", "0.1"))

TUT = {
    "row1": ("cylinderBottomDisk/axi", 538e-6, 2e-4, []),
    "row1-3D": ("cylinderBottomDisk/3D", 538e-6, 2e-4, []),
    "row2": ("cylinderLateralDisk", 538e-6, 2e-4, []),
    "row3": ("cylinderLateralSlot", 538e-6, 2e-4, []),
    "row4": ("boxBottomSlot/3D", 538e-6, 3.333e-5, []),
    "row5": ("boxLateralSlot/3D", 538e-6, 3.333e-5, []),
}


def run(name, row, qlpm=12, d=None, top_bc="inject", dil=True, coeffs=None,
        endTime=0.08, args=(), maxCo=None, perm=None, edits=()):
    """One run: the tutorial of row through siloCase's options (the
    tutorial's whole case comes from siloCase): Q_air [L/min], grain size
    d, top 'inject' (airInjectionPressure at Q_air, 0 = closed) or 'open'
    (p_f = 0), dilatancy on/off with PailhaPouliquenCoeffs entries coeffs,
    Courant limit maxCo, ErgunCoeffs entries perm (e.g. 'A=180,B=1.8'),
    foamDictionary edits (file, entry, value) of the made case."""
    src, d0, q0, extra = TUT[row]
    d = d or d0
    q = qlpm/6e4
    c = dict(K=K_CAL)
    c.update(coeffs or {})
    silo = ["-d", d, "-top", top_bc, "-Qair", q if top_bc == "inject" else 0,
            "-dilatancy", "PailhaPouliquen" if dil else "none"]
    if dil:
        silo += ["-dilatancyCoeffs", ",".join(f"{k}={v}" for k, v in c.items())]
    if maxCo:
        silo += ["-maxCo", maxCo]
    if perm:
        silo += ["-permeabilityCoeffs", perm]
    info = dict(name=name, row=row, d=d, Qair_lpm=qlpm, top=top_bc, maxCo=maxCo or "",
                dilatancy="PailhaPouliquen" if dil else "none",
                coeffs=(" ".join(f"{k}={v}" for k, v in c.items()) if dil else "")
                + (f" Ergun {perm}" if perm else "")
                + "".join(f" {e}={v}" for _, e, v in edits))
    return run_tutorial(os.path.join(tuts, src), os.path.join(runs, name),
                        silo, ["-endTime", str(endTime)] + list(args), info, edits)


if not os.environ.get("WM_PROJECT_DIR"):
    sys.exit("run.py: source the project's etc/bashrc first")
jobs = []
want = sys.argv[1:] or ["calib", "row1", "none", "rows", "sens"]
if "calib" in want:
    for K in (4, 7, 8, 16):
        jobs.append(dict(name=f"calib-K{K}", row="row1", qlpm=0, top_bc="open",
                         coeffs=dict(K=K), endTime=0.16))
    jobs.append(dict(name="calib-K7-tau2e-3", row="row1", qlpm=0, top_bc="open",
                     coeffs=dict(K=7, dilatationRelaxationTime=2e-3), endTime=0.16))
    jobs.append(dict(name="calib-K4-tau2e-3", row="row1", qlpm=0, top_bc="open",
                     coeffs=dict(K=4, dilatationRelaxationTime=2e-3), endTime=0.16))
    jobs.append(dict(name="calib-K7-maxCo0.1", row="row1", qlpm=0, top_bc="open",
                     coeffs=dict(K=7), endTime=0.16, maxCo=0.1))
# the row 1 points (tag, Q_air [L/min], d, top) and the other Table I rows
ROW1 = [("open", 0, None, "open"), ("closed", 0, None, "inject"),
        ("q6", 6, None, "inject"), ("q12", 12, None, "inject"),
        ("q24", 24, None, "inject"), ("d190-q12", 12, 190e-6, "inject"),
        ("d1129-q12", 12, 1129e-6, "inject")]
ROWS = [(r, 12) for r in ("row2", "row3", "row4", "row5", "row1-3D")] \
    + [(r, 2) for r in ("row4", "row5")]


def series(prefix, coeffs=None, row1=True, rows=True, skip=(), dil=True, perm=None):
    """Jobs for the row 1 points and/or the other rows, names prefix+..."""
    out = []
    if row1:
        for tag, q, d, tb in ROW1:
            if tag not in skip:
                out.append(dict(name=f"{prefix}row1-{tag}", row="row1", qlpm=q, d=d,
                                top_bc=tb, coeffs=coeffs, dil=dil, perm=perm,
                                endTime=0.3 if perm else
                                (0.16 if tb == "open" else 0.12)))
    if rows:
        out += [dict(name=f"{prefix}{r}-q{q}", row=r, qlpm=q, coeffs=coeffs, dil=dil,
                     perm=perm, endTime=0.3 if perm else 0.08)
                for r, q in ROWS]
    return out


if "row1" in want or "rows" in want:
    jobs += series("", row1="row1" in want, rows="rows" in want)
if "none" in want:
    jobs += series("none-", rows=False, dil=False)
if "gas" in want:
    # the noisy high-gas-flux runs: the pore-gas source of the dilation off,
    # and a longer lag of the imposed dilation
    jobs.append(dict(name="gas-q24-noPoreSource", row="row1", qlpm=24,
                     coeffs=dict(poreGasSource="no")))
    jobs.append(dict(name="gas-q24-tau3e-3", row="row1", qlpm=24,
                     coeffs=dict(dilatationRelaxationTime=3e-3)))
if "calibb" in want:
    # the one calibrated coefficient: b on row 1, d 538 um, open top
    for b in (0.6, 1.0, 1.5):
        jobs.append(dict(name=f"calibb-b{b}", row="row1", qlpm=0, top_bc="open",
                         coeffs=dict(b=b), endTime=0.16))
if "pred" in want:
    # every point with the calibrated b (B_CAL) and the default lag
    jobs += series("pred-", dict(b=float(os.environ.get("B_CAL", "0.31"))))
if "mac" in want:
    # every point with Macdonald et al.'s (1979) permeability constants for
    # smooth spheres, A 180 and B 1.8, instead of Ergun's 150 and 1.75; end
    # time 0.3 s (the steady stop ends most runs far sooner)
    jobs += series("mac-", dict(b=0.7), perm=MACDONALD)
if "mac3D" in want:
    # the row 1 points in 3D with Macdonald's constants
    for tag, q, d, tb in ROW1:
        if d is None:
            jobs.append(dict(name=f"mac3D-row1-{tag}", row="row1-3D", qlpm=q,
                             top_bc=tb, coeffs=dict(b=0.7), perm=MACDONALD,
                             endTime=0.4 if q == 0 else 0.12))
if "macmesh" in want:
    # the mesh study again with Macdonald's constants (axi dx 2 and 0.5 mm,
    # 3D dx/refine 6/3 and 3/1.5 mm; the defaults are mac-row1-q12 and
    # mac3D-row1-q12)
    for dx in (2, 0.5):
        jobs.append(dict(name=f"macmesh-row1-q12-dx{dx}", row="row1", qlpm=12,
                         coeffs=dict(b=0.7), perm=MACDONALD, args=("-dx", str(dx))))
    for dx in (6, 3):
        jobs.append(dict(name=f"macmesh3D-row1-q12-dx{dx}", row="row1-3D", qlpm=12,
                         coeffs=dict(b=0.7), perm=MACDONALD,
                         args=("-dx", str(dx), "-refine", str(dx/2))))
if "tvd" in want:
    # the packing on the faces of the solid flux with a TVD scheme instead
    # of upwind: row 1 at 12 L/min on the three axi meshes, open top
    for sch in ("vanLeer",):
        e = [("system/fvSchemes", "interpolationSchemes/interpolate(packing)", f"{sch} phi")]
        jobs.append(dict(name=f"tvd{sch}-row1-open", row="row1", qlpm=0, top_bc="open",
                         coeffs=dict(b=0.7), perm=MACDONALD, endTime=0.16, edits=e))
        for dx in (2, 1, 0.5):
            jobs.append(dict(name=f"tvd{sch}-row1-q12-dx{dx}", row="row1", qlpm=12,
                             coeffs=dict(b=0.7), perm=MACDONALD, args=("-dx", str(dx)),
                             edits=e))
if "dt" in want:
    # time-step dependence at a fixed mesh: row 1 at 12 L/min, maxCo 0.1
    # (default 0.2) on axi dx 2 and 1 mm
    for dx in (2, 1):
        jobs.append(dict(name=f"dt-row1-q12-dx{dx}-maxCo0.1", row="row1", qlpm=12,
                         coeffs=dict(b=0.7), perm=MACDONALD, args=("-dx", str(dx)),
                         maxCo=0.1))
if "fpe" in want:
    # bev-D20-b0.7 stops on a floating-point exception in GAMGSolver::scale
    # (p_rgh) at t = 0.117 s, every time: the same run without GAMG's
    # correction scaling, and with PCG for p_rgh
    # (p_rghFinal is set too: foamDictionary writes the $p_rgh it expanded)
    pcg = "{ solver PCG; preconditioner DIC; tolerance 1e-8; relTol %s; }"
    for tag, e in (("noScale", [("system/fvSolution", f"solvers/{s}/scaleCorrection", "false")
                                for s in ("p_rgh", "p_rghFinal")]),
                   ("PCG", [("system/fvSolution", "solvers/p_rgh", pcg % "0.01"),
                            ("system/fvSolution", "solvers/p_rghFinal", pcg % "0")])):
        jobs.append(dict(name=f"fpe{tag}-bev-D20-b0.7", row="row1", qlpm=0, top_bc="open",
                         coeffs=dict(b=0.7), endTime=0.24, args=("-D", "20"), edits=e))
if "muw" in want:
    # the thin boxes without air against Eq. (1)/(24): their Coulomb wall
    # friction muW (0.1, the paper's value after Staron et al.) at 0.2 and 0.3
    for r in ("row4", "row5"):
        for mu in (0.2, 0.3):
            jobs.append(dict(name=f"muw{mu}-open-{r}", row=r, qlpm=0, top_bc="open",
                             coeffs=dict(b=0.7), endTime=0.4, args=("-muW", str(mu))))
if "macmesh2" in want:
    # the calibration point (open top) and 24 L/min on the axi dx 2 and 0.5
    # mm meshes, Macdonald's constants (dx 1: mac-row1-open, mac-row1-q24)
    for dx in (2, 0.5):
        jobs.append(dict(name=f"macmesh-row1-open-dx{dx}", row="row1", qlpm=0,
                         top_bc="open", coeffs=dict(b=0.7), perm=MACDONALD,
                         endTime=0.3, args=("-dx", str(dx))))
        jobs.append(dict(name=f"macmesh-row1-q24-dx{dx}", row="row1", qlpm=24,
                         coeffs=dict(b=0.7), perm=MACDONALD, endTime=0.3,
                         args=("-dx", str(dx))))
if "macmeshns" in want:
    # row 1 at 12 L/min on the three axi meshes without the pore-gas source
    # of the dilation (poreGasSource no): is the mesh step in that coupling?
    for dx in (2, 1, 0.5):
        jobs.append(dict(name=f"macmeshns-row1-q12-dx{dx}", row="row1", qlpm=12,
                         coeffs=dict(b=0.7, poreGasSource="no"), perm=MACDONALD,
                         endTime=0.3, args=("-dx", str(dx))))
if "nl" in want:
    # the I of the rate law filtered over a grain-scale length l
    # (nonlocalLength): row 1 at 12 L/min on the three axi meshes, l = 0.5,
    # 1, 2 mm (about 1, 2, 4 d), b 0.7 unchanged
    for l in (0.5e-3, 1e-3, 2e-3):
        for dx in (2, 1, 0.5):
            jobs.append(dict(name=f"nl{l*1e3:g}-row1-q12-dx{dx}", row="row1", qlpm=12,
                             coeffs=dict(b=0.7, nonlocalLength=l), perm=MACDONALD,
                             endTime=0.3, args=("-dx", str(dx))))
if "nlcal" in want:
    # l = 2 mm: the calibration point (open top, dx 1 mm) at b 0.7, 1, 1.4
    for b in (0.7, 1.0, 1.4):
        jobs.append(dict(name=f"nl2-b{b}-row1-open", row="row1", qlpm=0, top_bc="open",
                         coeffs=dict(b=b, nonlocalLength=2e-3), perm=MACDONALD,
                         endTime=0.3))
if "nlmesh" in want:
    # l = 2 mm with b recalibrated on the open top (NL_B, default 1.1): the
    # open top, 12 and 24 L/min on the three axi meshes
    bn = float(os.environ.get("NL_B", "1.1"))
    for tag, q, tb in (("open", 0, "open"), ("q12", 12, "inject"), ("q24", 24, "inject")):
        for dx in (1, 2, 0.5):
            jobs.append(dict(name=f"nl2b{bn:g}-row1-{tag}-dx{dx}", row="row1", qlpm=q,
                             top_bc=tb, coeffs=dict(b=bn, nonlocalLength=2e-3),
                             perm=MACDONALD, endTime=0.3, args=("-dx", str(dx))))
if "gap" in want:
    # the thin boxes without air: cells across the 3.5 mm gap (and the slot)
    # 3 (the tutorials' refine 1.5 mm: open-row4/5-*), 4 (refine 1) and 5
    # (refine 0.7), dx 3 mm elsewhere; dilatant and none
    for r in ("row4", "row5"):
        for rf in (1.0, 0.7):
            for dil in (True, False):
                jobs.append(dict(name=f"gap{rf}-open-{r}-{'b0.7' if dil else 'none'}", row=r,
                                 qlpm=0, top_bc="open", dil=dil, coeffs=dict(b=0.7),
                                 endTime=0.4, args=("-refine", str(rf))))
if "ksens" in want:
    # the dilatancy constant K (Pailha and Pouliquen's 4.09; "of order 1-5")
    # at b 0.7 with Macdonald's constants: open top, 12 and 24 L/min, axi
    # dx 1 mm (K 4 is mac-row1-*)
    for K in (1, 2, 16):
        for tag, q, tb in (("open", 0, "open"), ("q12", 12, "inject"), ("q24", 24, "inject")):
            jobs.append(dict(name=f"ksens-K{K}-row1-{tag}", row="row1", qlpm=q, top_bc=tb,
                             coeffs=dict(K=K, b=0.7), perm=MACDONALD, endTime=0.3))
if "mesh3Dfine" in want:
    # row 1 in 3D one level finer than macmesh's: dx/refine 2/1 mm, at 12
    # L/min, and the open top, 6 and 24 L/min (the sweep's points)
    for tag, q, tb in (("q12", 12, "inject"), ("open", 0, "open"), ("q6", 6, "inject"),
                       ("q24", 24, "inject")):
        jobs.append(dict(name=f"macmesh3D-row1-{tag}-dx2", row="row1-3D", qlpm=q,
                         top_bc=tb, coeffs=dict(b=0.7), perm=MACDONALD,
                         endTime=0.4 if q == 0 else 0.3,
                         args=("-dx", "2", "-refine", "1")))
if "dmesh" in want:
    # the grain sizes at 12 L/min and Beverloo's D 15 / 20 mm (open top) on
    # the axi dx 2 (and for the grain sizes 0.5) mm meshes; dx 1 is
    # mac-row1-d*-q12 and bev-D*-b0.7
    for d in (190e-6, 1129e-6):
        for dx in (2, 0.5):
            jobs.append(dict(name=f"dmesh-row1-d{d*1e6:.0f}-q12-dx{dx}", row="row1", qlpm=12,
                             d=d, coeffs=dict(b=0.7), perm=MACDONALD, endTime=0.3,
                             args=("-dx", str(dx))))
    for D in (15, 20):
        jobs.append(dict(name=f"dmesh-bev-D{D}-dx2", row="row1", qlpm=0, top_bc="open",
                         coeffs=dict(b=0.7), endTime=0.16 if D < 20 else 0.24,
                         args=("-D", str(D), "-dx", "2")))
if "rowmesh" in want:
    # rows 2-5 at 12 L/min on a finer and a coarser mesh than their tutorials'
    # (cylinders dx/refine 4/2 -> 3/1.5 and 6/3 mm, boxes 3/1.5 -> 2/1 and
    # 4.5/2.25 mm); the default meshes are mac-row*-q12
    for r, levels in (("row2", (3, 6)), ("row3", (3, 6)), ("row4", (2, 4.5)),
                      ("row5", (2, 4.5))):
        for dx in levels:
            jobs.append(dict(name=f"rowmesh-{r}-q12-dx{dx:g}", row=r, qlpm=12,
                             coeffs=dict(b=0.7), perm=MACDONALD, endTime=0.3,
                             args=("-dx", str(dx), "-refine", str(dx/2))))
if "bulkperm" in want:
    # diagnosis: the gas sees the bulk packing (localPermeability no) while
    # the grains dilate as before (b 0.7): open top, 6, 12, 24 L/min on dx 1,
    # 12 L/min on dx 2 and 0.5 mm
    for tag, q, tb, dx in (("open", 0, "open", 1), ("q6", 6, "inject", 1),
                           ("q12", 12, "inject", 1), ("q24", 24, "inject", 1),
                           ("q12", 12, "inject", 2), ("q12", 12, "inject", 0.5)):
        jobs.append(dict(name=f"bulkperm-row1-{tag}" + ("" if dx == 1 else f"-dx{dx}"),
                         row="row1", qlpm=q, top_bc=tb,
                         coeffs=dict(b=0.7, localPermeability="no"), perm=MACDONALD,
                         endTime=0.3, args=("-dx", str(dx))))
if "wperm" in want:
    # diagnosis: the gas sees only a share w of the dilation
    # (permeabilityDilation: the permeability of phib - w (phib - phi)),
    # b 0.7, row 1 axi dx 1 mm: open top, closed top, 6, 12, 24 L/min at
    # w 0.6 and 0.8 (w 1 is the default model, w 0 the bulkperm runs)
    for w in (0.6, 0.8):
        for tag, q, tb in (("open", 0, "open"), ("closed", 0, "inject"), ("q6", 6, "inject"),
                           ("q12", 12, "inject"), ("q24", 24, "inject")):
            jobs.append(dict(name=f"wperm{w:g}-row1-{tag}", row="row1", qlpm=q,
                             top_bc=tb, coeffs=dict(b=0.7, permeabilityDilation=w),
                             perm=MACDONALD, endTime=0.3))
if "wpermrows" in want:
    # the same on the other rows at 12 L/min (default tutorial meshes), w WPERM
    w = float(os.environ.get("WPERM", "0.8"))
    for r in ("row2", "row3", "row4", "row5", "row1-3D"):
        jobs.append(dict(name=f"wperm{w:g}-{r}-q12", row=r, qlpm=12,
                         coeffs=dict(b=0.7, permeabilityDilation=w), perm=MACDONALD,
                         endTime=0.3))


def n_calibration(n, bs):
    """The open top of row 1 (axi dx 1 mm) for phi_eq = phib/(1 + (b I)^n)
    at each b of bs: the calibration of b for that n"""
    for b in bs:
        jobs.append(dict(name=f"ncal-n{n:g}-b{b}-row1-open", row="row1", qlpm=0,
                         top_bc="open", coeffs=dict(b=b, n=n), perm=MACDONALD,
                         endTime=0.3))


if "ncal" in want:
    # phi_eq = phib/(1 + (b I)^2): the dilation confined to high I (near the
    # exit); b calibrated on the open top
    n_calibration(2, (1.0, 1.4, 1.5, 2.0))
if "nrows" in want:
    # n 2, b 1.4 on the other rows and grain sizes at 12 L/min (default
    # tutorial meshes): does the confined dilation help beyond row 1 axi?
    for r in ("row2", "row3", "row4", "row5", "row1-3D"):
        jobs.append(dict(name=f"nrows-n2-b1.4-{r}-q12", row=r, qlpm=12,
                         coeffs=dict(b=1.4, n=2), perm=MACDONALD, endTime=0.3))
    for d in (190e-6, 1129e-6):
        jobs.append(dict(name=f"nrows-n2-b1.4-row1-d{d*1e6:.0f}-q12", row="row1", qlpm=12,
                         d=d, coeffs=dict(b=1.4, n=2), perm=MACDONALD, endTime=0.3))
if "n3" in want:
    # n 3: the open top at b 1.2 and 1.5 (calibration), then 12 and 24 L/min
    # at N3B (default 1.8)
    n_calibration(3, (1.2, 1.5, 1.8))
    b3 = float(os.environ.get("N3B", "1.8"))
    for tag, q in (("q12", 12), ("q24", 24)):
        jobs.append(dict(name=f"npred-n3-b{b3:g}-row1-{tag}", row="row1", qlpm=q,
                         coeffs=dict(b=b3, n=3), perm=MACDONALD, endTime=0.3))
if "n15" in want:
    # n 1.5, between SedFoam's 1 and the probe's 2: the open top at b 0.9,
    # 1.0, 1.1 (calibration), then the points of nrows and 6 / 12 / 24 L/min
    # and the closed top at b N15B (default 1.0)
    n_calibration(1.5, (0.9, 1.0, 1.1))
    b15 = float(os.environ.get("N15B", "1.0"))
    c15 = dict(b=b15, n=1.5)
    for tag, q, tb in (("closed", 0, "inject"), ("q6", 6, "inject"), ("q12", 12, "inject"),
                       ("q24", 24, "inject")):
        jobs.append(dict(name=f"npred-n1.5-b{b15:g}-row1-{tag}", row="row1", qlpm=q,
                         top_bc=tb, coeffs=c15, perm=MACDONALD, endTime=0.3))
    for r in ("row2", "row3", "row4", "row5", "row1-3D"):
        jobs.append(dict(name=f"nrows-n1.5-b{b15:g}-{r}-q12", row=r, qlpm=12,
                         coeffs=c15, perm=MACDONALD, endTime=0.3))
    for d in (190e-6, 1129e-6):
        jobs.append(dict(name=f"nrows-n1.5-b{b15:g}-row1-d{d*1e6:.0f}-q12", row="row1",
                         qlpm=12, d=d, coeffs=c15, perm=MACDONALD, endTime=0.3))
if "n15more" in want:
    # n 1.5, b 1.1 beyond n15: the row 1 points in 3D (tutorial mesh), and
    # 12 / 24 L/min and the open top on the axi dx 2 and 0.5 mm meshes
    c15 = dict(b=1.1, n=1.5)
    for tag, q, d, tb in ROW1:
        if d is None and tag != "q12":
            jobs.append(dict(name=f"n15-3D-row1-{tag}", row="row1-3D", qlpm=q,
                             top_bc=tb, coeffs=c15, perm=MACDONALD,
                             endTime=0.4 if q == 0 else 0.12))
    for tag, q, tb in (("open", 0, "open"), ("q12", 12, "inject"), ("q24", 24, "inject")):
        for dx in (2, 0.5):
            jobs.append(dict(name=f"n15mesh-row1-{tag}-dx{dx}", row="row1", qlpm=q,
                             top_bc=tb, coeffs=c15, perm=MACDONALD,
                             endTime=0.3, args=("-dx", str(dx))))
if "npred" in want:
    # n 2 with its calibrated b (NB, default 1.4): 12 and 24 L/min, and 12
    # L/min on the axi dx 2 and 0.5 mm meshes
    bn = float(os.environ.get("NB", "1.4"))
    for tag, q, dx in (("q12", 12, 1), ("q24", 24, 1), ("q12", 12, 2), ("q12", 12, 0.5)):
        jobs.append(dict(name=f"npred-n2-b{bn:g}-row1-{tag}" + ("" if dx == 1 else f"-dx{dx}"),
                         row="row1", qlpm=q, coeffs=dict(b=bn, n=2), perm=MACDONALD,
                         endTime=0.3, args=("-dx", str(dx))))
if "kcal" in want:
    # b recalibrated on the open top for K 1 and 2 (b 0.7: ksens-K*-row1-open)
    for K, bs in ((1, (1.0, 1.4)), (2, (0.85, 1.0))):
        for b in bs:
            jobs.append(dict(name=f"kcal-K{K}-b{b}-row1-open", row="row1", qlpm=0,
                             top_bc="open", coeffs=dict(K=K, b=b), perm=MACDONALD,
                             endTime=0.3))
if "kpred" in want:
    # 12 and 24 L/min with K and its recalibrated b (KB="K:b,K:b")
    for kb in os.environ.get("KB", "").split(","):
        if kb:
            K, b = kb.split(":")
            for tag, q in (("q12", 12), ("q24", 24)):
                jobs.append(dict(name=f"kpred-K{K}-b{b}-row1-{tag}", row="row1", qlpm=q,
                                 coeffs=dict(K=float(K), b=float(b)), perm=MACDONALD,
                                 endTime=0.3))
if "kmesh" in want:
    # K 1 at 12 L/min on the axi dx 2 and 0.5 mm meshes (dx 1: ksens-K1-row1-q12)
    for dx in (2, 0.5):
        jobs.append(dict(name=f"kmesh-K1-row1-q12-dx{dx}", row="row1", qlpm=12,
                         coeffs=dict(K=1, b=0.7), perm=MACDONALD, endTime=0.3,
                         args=("-dx", str(dx))))
if "mesh" in want:
    # the dilatant row 1 (12 L/min, b = 0.7) on the axi mesh at dx 2 and 0.5 mm
    for dx in (2, 0.5):
        jobs.append(dict(name=f"mesh-row1-q12-dx{dx}", row="row1", qlpm=12,
                         coeffs=dict(b=0.7), args=("-dx", str(dx))))
if "meshnone" in want:
    for dx in (2, 1, 0.5):
        jobs.append(dict(name=f"meshnone-row1-q12-dx{dx}", row="row1", qlpm=12,
                         dil=False, args=("-dx", str(dx))))
if "open" in want:
    for r in ("row2", "row3", "row4", "row5", "row1-3D"):
        for dil in (True, False):
            jobs.append(dict(name=f"open-{r}-{'b0.7' if dil else 'none'}", row=r, qlpm=0,
                             top_bc="open", dil=dil, coeffs=dict(b=0.7), endTime=0.4))
if "mesh3D" in want:
    for dx in (6, 3):
        jobs.append(dict(name=f"mesh3D-row1-q12-dx{dx}", row="row1-3D", qlpm=12,
                         coeffs=dict(b=0.7), args=("-dx", str(dx), "-refine", str(dx/2))))
if "tau3" in want:
    # the row 1 points but 24 L/min (gas-q24-tau3e-3) and the other rows with
    # the lag tau = 3 ms (b 0.31)
    jobs += series("tau3-", dict(dilatationRelaxationTime=3e-3), skip=("q24",))
if "sens" in want:
    for k, v in (("phiMin", 0.25), ("phiMin", 0.35), ("b", 0.2), ("b", 0.5),
                 ("dilatationRelaxationTime", 5e-4),
                 ("dilatationRelaxationTime", 2e-3)):
        jobs.append(dict(name=f"sens-{k}{v}", row="row1", qlpm=12,
                         coeffs={k: v}))
if "bev" in want:
    # Q against D with the top open (Eq. 1: Q0 = C rho_b sqrt(g) (D - k d)^5/2)
    for D in (10, 15, 20):
        for dil in (True, False):
            if D == 10 and dil:
                continue                      # pred-row1-open
            jobs.append(dict(name=f"bev-D{D}-{'b0.7' if dil else 'none'}", row="row1",
                             qlpm=0, top_bc="open", dil=dil, coeffs=dict(b=0.7),
                             endTime=0.16 if D < 20 else 0.24, args=("-D", str(D))))
if "bev3D" in want:
    # the same Beverloo curve on the 3D tutorial's gmsh mesh (dx/refine 4/2
    # mm), Macdonald's constants, b 0.7 and none; D 10 is mac3D-row1-open
    # and open-row1-3D-none
    for D in (15, 20):
        for dil in (True, False):
            jobs.append(dict(name=f"bev3D-D{D}-{'b0.7' if dil else 'none'}", row="row1-3D",
                             qlpm=0, top_bc="open", dil=dil, coeffs=dict(b=0.7),
                             perm=MACDONALD, endTime=0.4, args=("-D", str(D))))
if "nbev" in want:
    # the open-top Beverloo curve of row 1 (D 15, 20 mm; D 10 is the
    # calibration run) for n 1 / 1.5 / 2 with b calibrated at D 10, all with
    # Macdonald's constants: Eq. (1) over D, top open, is the data that could
    # fix n without the air points
    for n, b in ((1, 0.7), (1.5, 1.1), (2, 1.4)):
        for D in (15, 20):
            jobs.append(dict(name=f"nbev-n{n:g}-b{b:g}-D{D}", row="row1", qlpm=0,
                             top_bc="open", coeffs=dict(b=b, n=n), perm=MACDONALD,
                             endTime=0.16 if D < 20 else 0.24, args=("-D", str(D))))
if "outlet" in want or "outletmesh" in want:
    # the falling jet below the orifice (siloMesh -outlet: an open column
    # of the orifice's cross-section and depth OUTLET mm (10); the orifice
    # plane is interior, so the grains' pressure and the gas pressure there
    # come out of the flow instead of being held at 0), b OUTLETB (0.54),
    # Macdonald's constants, row 1 axi
    pts = [("open", 0, "open"), ("closed", 0, "inject"), ("q6", 6, "inject"),
           ("q12", 12, "inject"), ("q24", 24, "inject")]
    if "outlet" in want:
        for tag, q, tb in pts:
            jobs.append(dict(name=f"outlet{depth}-b{ob:g}-row1-{tag}", row="row1", qlpm=q,
                             top_bc=tb, coeffs=dict(b=ob), perm=MACDONALD, endTime=0.3,
                             args=("-outlet", depth)))
    if "outletmesh" in want:
        for dx in (2, 0.5):
            for tag, q, tb in (pts[0], pts[3], pts[4]):
                jobs.append(dict(name=f"outlet{depth}-b{ob:g}-row1-{tag}-dx{dx:g}", row="row1",
                                 qlpm=q, top_bc=tb, coeffs=dict(b=ob), perm=MACDONALD,
                                 endTime=0.3, args=("-outlet", depth, "-dx", str(dx))))
if "outletrows" in want or "outletmore" in want:
    # the outlet column (OUTLET mm) on the other silos at 12 L/min, default
    # tutorial meshes, b OUTLETB; row 2's lateral disk (a staircase of wall
    # faces) cannot carry one
    if "outletrows" in want:
        for r in ("row3", "row4", "row5", "row1-3D"):
            jobs.append(dict(name=f"outlet{depth}-b{ob:g}-{r}-q12", row=r, qlpm=12,
                             coeffs=dict(b=ob), perm=MACDONALD, endTime=0.3,
                             args=("-outlet", depth)))
        for r in ("row3", "row4", "row5", "row1-3D"):
            jobs.append(dict(name=f"outlet{depth}-b{ob:g}-{r}-open", row=r, qlpm=0,
                             top_bc="open", coeffs=dict(b=ob), perm=MACDONALD,
                             endTime=0.4, args=("-outlet", depth)))
    if "outletmore" in want:
        # the grain sizes, Beverloo (D 15, 20 mm, open top), the column's
        # depth (5, 20 mm at 12 L/min), row 1 axi
        for tag, dd in (("d190", 190e-6), ("d1129", 1129e-6)):
            jobs.append(dict(name=f"outlet{depth}-b{ob:g}-row1-{tag}-q12", row="row1",
                             qlpm=12, d=dd, coeffs=dict(b=ob), perm=MACDONALD,
                             endTime=0.3, args=("-outlet", depth)))
        for D in (15, 20):
            jobs.append(dict(name=f"outlet{depth}-b{ob:g}-bev-D{D}", row="row1", qlpm=0,
                             top_bc="open", coeffs=dict(b=ob), perm=MACDONALD,
                             endTime=0.16 if D < 20 else 0.24,
                             args=("-outlet", depth, "-D", str(D))))
        for h in (5, 20):
            jobs.append(dict(name=f"outlet{h}-b{ob:g}-row1-q12", row="row1", qlpm=12,
                             coeffs=dict(b=ob), perm=MACDONALD, endTime=0.3,
                             args=("-outlet", str(h))))
if "tension" in want:
    # grains that cannot carry tension (tensionViscosity zeta, ZETA Pa s,
    # default 0.1), with the outlet column (OUTLET mm) and b OUTLETB:
    # row 1 axi open / 12 / 24 L/min on dx 2, 1, 0.5 mm (TENSIONDX)
    for dx in os.environ.get("TENSIONDX", "2,1,0.5").split(","):
        for tag, q, tb in (("open", 0, "open"), ("q12", 12, "inject"), ("q24", 24, "inject")):
            jobs.append(dict(name=f"tension{z:g}-outlet{depth}-b{ob:g}-row1-{tag}-dx{dx}",
                             row="row1", qlpm=q, top_bc=tb,
                             coeffs=dict(b=ob, tensionViscosity=z), perm=MACDONALD,
                             endTime=0.3, args=("-outlet", depth, "-dx", dx)))
if "tensionrows" in want:
    # the same on the other silos (12 L/min and open top, default meshes)
    # and the grain sizes and Beverloo of row 1
    co = dict(b=ob, tensionViscosity=z)
    pre = f"tension{z:g}-outlet{depth}-b{ob:g}"
    for r in ("row3", "row4", "row5", "row1-3D"):
        jobs.append(dict(name=f"{pre}-{r}-q12", row=r, qlpm=12, coeffs=co,
                         perm=MACDONALD, endTime=0.3, args=("-outlet", depth)))
        jobs.append(dict(name=f"{pre}-{r}-open", row=r, qlpm=0, top_bc="open", coeffs=co,
                         perm=MACDONALD, endTime=0.4, args=("-outlet", depth)))
    for tag, dd in (("d190", 190e-6), ("d1129", 1129e-6)):
        jobs.append(dict(name=f"{pre}-row1-{tag}-q12", row="row1", qlpm=12, d=dd,
                         coeffs=co, perm=MACDONALD, endTime=0.3, args=("-outlet", depth)))
    for D in (15, 20):
        jobs.append(dict(name=f"{pre}-bev-D{D}", row="row1", qlpm=0, top_bc="open",
                         coeffs=co, perm=MACDONALD, endTime=0.3,
                         args=("-outlet", depth, "-D", str(D))))
    for tag, q, tb in (("closed", 0, "inject"), ("q6", 6, "inject")):
        jobs.append(dict(name=f"{pre}-row1-{tag}-dx1", row="row1", qlpm=q, top_bc=tb,
                         coeffs=co, perm=MACDONALD, endTime=0.3,
                         args=("-outlet", depth, "-dx", "1")))
only = os.environ.get("ONLY")       # comma-separated run names
if only:
    jobs = [j for j in jobs if j["name"] in only.split(",")]
os.makedirs(runs, exist_ok=True)
with ThreadPoolExecutor(max_workers=int(os.environ.get("JOBS", "2"))) as ex:
    results = list(ex.map(lambda j: run(**j), jobs))
keys = ["name", "row", "d", "Qair_lpm", "top", "maxCo", "dilatancy", "coeffs", "rc",
        "found", "Q", "QHalvesDiff", "QModel", "Q0Model", "QModelDiff",
        "cells", "steps", "cpu", "wall"]
merge_csv(os.path.join(here, "results.csv"), results, keys)
