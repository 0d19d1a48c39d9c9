#!/usr/bin/python3
"""The formulations of the granular phase judged by one protocol (issue 24):
each point of the experiments run on three meshes refined at the orifice,
each mesh a copy of the point's tutorial run by its own Allrun (the whole
case from siloCase) with the formulation's entries set by foamDictionary
after `Allrun -prepare`, to its steady stop.  post.py turns results.csv into
the converged tables (gdf.convergence: observed order, Richardson limit,
GCI) of tables.md.

    validation/formulations/run.py FORM [POINT ...]   (default: every point)
    validation/formulations/run.py FORM calib B,B,...  the open top of row 1
                                                      at these b (calibration)
    validation/formulations/run.py FORM rerun          every row of FORM in
                                                      results.csv again, each
                                                      with its own b, refine
                                                      and extra (after a
                                                      change of the template)

FORM is one of FORMULATIONS below; B_<FORM> in the environment sets the b
of its predictions (default: its calibrated value, CALIBRATED); EXTRA adds
siloCase options to every run (recorded in the CSV's 'extra' column), e.g.
EXTRA="-maxCo 0.1" for the Beverloo points on the finest mesh, where the
default 0.2 trips the stability guard.  Runs one
case at a time (JOBS=2 for two); ONLY=substring picks runs; REFINES=a,b,...
replaces the point's orifice cell sizes (e.g. finer meshes of one point).  Every run's
case stays in runs/NAME (git-ignored).
"""
import os, sys
from concurrent.futures import ThreadPoolExecutor
here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(here, "..", "lib"))
from tutorialRuns import run_tutorial, merge_csv  # noqa: E402
top = os.path.abspath(os.path.join(here, "..", ".."))
tut = lambda *p: os.path.join(top, "tutorials", *p)
runs = os.path.join(here, "runs")
GP = "constant/granularProperties"

LPM = 1/60000.0          # 1 L/min in m3/s

# formulation: (description, edits of constant/granularProperties[,
# siloCase options[, {variant: the orifice cell sizes of its mesh series}]])
FORMULATIONS = {
    "rate": ("rateDilatancy, PailhaPouliquen, lag 3 ms (the tutorials')",
             []),
    "column": ("rateDilatancy with the falling jet: a 10 mm open column below"
               " the orifice (siloMesh -outlet 10), so that both pressures at"
               " the orifice plane come out of the flow",
               [], ["-outlet", "10"]),
    "implicit": ("the rate law with the pressure implicit, no lag "
                 "(frictionalDilatancy, frictionCoupling no)",
                 [(GP, "granularPhaseModel", "frictionalDilatancy"),
                  (GP, "frictionalDilatancyCoeffs",
                   "{ frictionCoupling no; }")]),
    "frictional": ("frictionalDilatancy: tan(psi) added to mu(I), the "
                   "pressure implicit",
                   [(GP, "granularPhaseModel", "frictionalDilatancy")]),
    "gasPhib": ("rate, the gas seeing the undilated bed (PailhaPouliquen "
                "localPermeability no): a probe of how much of the air "
                "points' miss is the permeability of the dilated zone",
                [(GP, "PailhaPouliquenCoeffs/localPermeability", "no")]),
    "fluidity": ("nonlocalFluidity (Kamrin-Koval, glass beads) with "
                 "rateDilatancy",
                 [(GP, "granularViscosityModel", "nonlocalFluidity"),
                  (GP, "muICoeffs", None),
                  (GP, "nonlocalFluidityCoeffs",
                   "{ A 0.48; muS 0.3819; mu2 0.6435; I0 0.279; }")]),
    "annulus": ("rateDilatancy with Beverloo's empty annulus: the grains "
                "leave through D - k d, k 1.5 (Nedderman et al. 1982), the "
                "gas through D (siloCase -emptyAnnulus 1.5; axi only)",
                [], ["-emptyAnnulus", "1.5"],
                # the rim (k d/2: 0.4035 mm at d 538 um) in 4, 2 and 1
                # cells: a refinement family of the rim's own lip too
                {"axi": lambda opts: rim_cells(opts, 1.5)}),
}


def rim_cells(opts, k):
    """Orifice cell sizes [mm] that put the rim k d/2 in 4, 2 and 1 cells
    (a hair over w/n, so that ceil(w/size) is n)."""
    d = float(opts[opts.index("-d") + 1]) if "-d" in opts else 538e-6
    w = k * d / 2 * 1e3
    return [float("%.4g" % (w / n * (1 + 1e-4))) for n in (4, 2, 1)]
# b of the predictions, from the calibration (post.py prints it); implicit
# and frictional take the rate law's 0.8: their own open-top series did not
# converge (implicit b 0.7) or did not finish (frictional)
CALIBRATED = {"rate": 0.9, "gasPhib": 0.8, "column": 0.92, "implicit": 0.8,
              "frictional": 0.8, "fluidity": 0.61, "annulus": 0.29}

# mesh series: (variant, dx, [refine fine..coarse], mesher)
AXI = ("axi", 2, [0.25, 0.5, 1], "blockMesh")
CYL3D = ("3D", 4, [1, 1.41, 2], None)
BOX3D = ("3D", 3, [0.75, 1.06, 1.5], None)

Q12 = ["-Qair", str(12*LPM)]
OPEN = ["-top", "open", "-Qair", "0"]
# point: (tutorial folder, siloCase options, mesh series)
POINTS = {
    "row1-open": (tut("cylinderBottomDisk", "axi"), OPEN, AXI),
    "row1-closed": (tut("cylinderBottomDisk", "axi"), ["-Qair", "0"], AXI),
    "row1-6": (tut("cylinderBottomDisk", "axi"), ["-Qair", str(6*LPM)], AXI),
    "row1-12": (tut("cylinderBottomDisk", "axi"), Q12, AXI),
    "row1-24": (tut("cylinderBottomDisk", "axi"), ["-Qair", str(24*LPM)], AXI),
    "row1-36": (tut("cylinderBottomDisk", "axi"), ["-Qair", str(36*LPM)], AXI),
    "row1-d190-12": (tut("cylinderBottomDisk", "axi"), Q12 + ["-d", "190e-6"],
                     AXI),
    "row1-d1129-12": (tut("cylinderBottomDisk", "axi"),
                      Q12 + ["-d", "1129e-6"], AXI),
    "bev-D15-open": (tut("cylinderBottomDisk", "axi"), OPEN + ["-D", "15"],
                     AXI),
    "bev-D20-open": (tut("cylinderBottomDisk", "axi"), OPEN + ["-D", "20"],
                     AXI),
    "row1-3D-12": (tut("cylinderBottomDisk", "3D"), Q12, CYL3D),
    "row2-12": (tut("cylinderLateralDisk"), Q12, CYL3D),
    "row3-12": (tut("cylinderLateralSlot"), Q12, CYL3D),
    "row4-12": (tut("boxBottomSlot", "3D"), Q12, BOX3D),
    "row5-12": (tut("boxLateralSlot", "3D"), Q12, BOX3D),
    "row4-2": (tut("boxBottomSlot", "3D"), ["-Qair", str(2*LPM)], BOX3D),
    "row5-2": (tut("boxLateralSlot", "3D"), ["-Qair", str(2*LPM)], BOX3D),
    "row4-open": (tut("boxBottomSlot", "3D"), OPEN, BOX3D),
    "row5-open": (tut("boxLateralSlot", "3D"), OPEN, BOX3D),
}
KEYS = ["name", "form", "point", "b", "variant", "dx", "refine", "extra", "rc",
        "found", "Q", "QHalvesDiff", "QModel", "Q0Model", "QModelDiff",
        "cells", "steps", "cpu", "wall", "Rep", "inertialShare"]


def case_runs(form, point, b, refines=None, extra=None):
    """The three runs of a point: (name, src, allrun args, info, edits).
    refines and extra default to the environment's REFINES and EXTRA, then
    to the point's (or the formulation's) mesh series and none."""
    src, opts, (variant, dx, series, mesher) = POINTS[point]
    edits = list(FORMULATIONS[form][1])
    opts = list(opts) + ["-dilatancyCoeffs", "b=%g" % b] \
        + list(FORMULATIONS[form][2] if len(FORMULATIONS[form]) > 2 else [])
    out = []
    if extra is None:
        extra = os.environ.get("EXTRA", "").split()
    if refines is None and os.environ.get("REFINES"):
        refines = [float(v) for v in os.environ["REFINES"].split(",")]
    if refines is None:
        refines = series
        if len(FORMULATIONS[form]) > 3 and variant in FORMULATIONS[form][3]:
            refines = FORMULATIONS[form][3][variant](opts)
    for rf in refines:
        name = "%s-b%g-%s-r%g" % (form, b, point, rf)
        args = ["-dx", str(dx), "-refine", str(rf)] + extra
        if mesher:
            args += ["-mesher", mesher]
        info = dict(name=name, form=form, point=point, b=b, variant=variant,
                    dx=dx, refine=rf, extra=" ".join(extra))
        out.append((name, src, args + opts, info, edits))
    return out


def run_one(job):
    name, src, args, info, edits = job
    return run_tutorial(src, os.path.join(runs, name), [], args, info, edits)


if __name__ == "__main__":
    if len(sys.argv) < 2 or sys.argv[1] not in FORMULATIONS:
        sys.exit(__doc__)
    form = sys.argv[1]
    jobs = []
    if len(sys.argv) > 2 and sys.argv[2] == "calib":
        for b in sys.argv[3].split(","):
            jobs += case_runs(form, "row1-open", float(b))
    elif len(sys.argv) > 2 and sys.argv[2] == "rerun":
        import csv
        for r in csv.DictReader(open(os.path.join(here, "results.csv"))):
            if r["form"] == form:
                jobs += case_runs(form, r["point"], float(r["b"]),
                                  [float(r["refine"])], r["extra"].split())
    else:
        b = float(os.environ.get("B_" + form, CALIBRATED[form]))
        for point in sys.argv[2:] or list(POINTS):
            jobs += case_runs(form, point, b)
    only = os.environ.get("ONLY")
    if only:
        jobs = [j for j in jobs if only in j[0]]
    os.makedirs(runs, exist_ok=True)
    with ThreadPoolExecutor(int(os.environ.get("JOBS", "1"))) as ex:
        for res in ex.map(run_one, jobs):
            merge_csv(os.path.join(here, "results.csv"), [res], KEYS)
