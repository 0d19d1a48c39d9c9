#!/usr/bin/python3
"""Time to answer: Q error against solver CPU for the Courant
limit (maxCo = maxAlphaCo 0.2 / 0.5 / 1), the steady-state stop of
orificeMassFlow and cheaper pore-pressure settings, on copies of the
tutorials (the tutorials themselves are not changed).

    validation/timeToAnswer/run.py [NAME ...]     # default: all runs
    validation/timeToAnswer/run.py -list
    validation/timeToAnswer/run.py -collect       # rebuild results.csv
    validation/timeToAnswer/run.py -tutorials [old|default|dilOld|...]
                                    # every tutorial, default against old

The named RUNS (first study) edit the templates as they were before commit
6d00d81 and call run_tutorial as it was on branch issue12: rerun them
from a checkout of 534b65c.
-tutorials makes each case with siloCase and edits today's templates.

Runs go to run/timeToAnswer/<name> (git-ignored); rows are merged into
validation/timeToAnswer/results.csv; post.py draws the chart.
"""
import os, re, sys

here = os.path.dirname(os.path.abspath(__file__))
top = os.path.dirname(os.path.dirname(here))
sys.path.insert(0, os.path.join(top, "validation", "lib"))
sys.path.insert(0, os.path.join(top, "python"))
from tutorialRuns import run_tutorial, merge_csv, tutorial_allrun_options  # noqa: E402
from gdf import records  # noqa: E402

RUN = os.path.join(top, "run", "timeToAnswer")
AXI = os.path.join(top, "tutorials", "cylinderBottomDisk", "axi")
T3D = os.path.join(top, "tutorials", "cylinderBottomDisk", "3D")

# Today's pf solve is the tutorials' line; "fast" is the proposed one:
# GAMG, loose non-final Picard iterations, a tight pfFinal, one Picard
# iteration accepted when K has changed by < ForchheimerTolerance.
PF_FAST = ("pf { solver GAMG; smoother DIC; tolerance 1e-10; relTol 0.05; }\n"
           "    pfFinal { solver GAMG; smoother DIC; tolerance 1e-10; relTol 0; }")


def edits(co=None, stop=None, pf=None, gas=None, ftol=None, minIter=None):
    e = []
    if co is not None:
        e += [("system/controlDict", r"^maxCo\s+.*;", f"maxCo           {co};"),
              ("system/controlDict", r"^maxAlphaCo\s+.*;", f"maxAlphaCo      {co};")]
    if stop is not None:
        tol, win = stop
        e += [("system/controlDict", r"^(\s+)writePrecision  10;",
               r"\1writePrecision  10;\n\1steadyStop { tolerance %g; minWindow %g; }"
               % (tol, win))]
    if pf == "fast":
        e += [("system/fvSolution", r"^\s*pf \{.*\}", "    " + PF_FAST)]
    elif pf is not None:
        e += [("system/fvSolution", r"^\s*pf \{.*\}", "    " + pf)]
    if gas is not None:
        e += [("constant/gasProperties", r"^gasModel\s+\w+;", f"gasModel {gas};")]
    if ftol is not None:
        e += [("constant/gasProperties", r"^ForchheimerTolerance\s+.*;",
               f"ForchheimerTolerance {ftol};")]
    if minIter is not None:
        e += [("constant/gasProperties", r"^(ForchheimerTolerance\s+.*;)",
               r"\1" + f"\nminForchheimerIter {minIter};")]
    return e


STOP = (0.005, 0.02)   # steadyStop: tolerance 0.5 %, minimum window 20 ms
NEW = dict(pf="fast", ftol=1e-4, minIter=1)

# name: (tutorial, Allrun args, edits, description)
RUNS = {
    # axi main job: reference = today's settings, fixed end 0.2 s
    "axi_ref":        (AXI, [], edits(), "today: maxCo 0.2, PCG pf, end 0.2 s"),
    # pore-pressure solve at fixed end 0.1 s (gas cost against dry)
    "axi_dry_01":     (AXI, ["-endTime", "0.1"], edits(gas="none"), "dry, end 0.1 s"),
    "axi_darcy_01":   (AXI, ["-endTime", "0.1"], edits(gas="Darcy"), "Darcy today, end 0.1 s"),
    "axi_darcyNew_01": (AXI, ["-endTime", "0.1"], edits(gas="Darcy", **NEW), "Darcy new pf, end 0.1 s"),
    "axi_forch_01":   (AXI, ["-endTime", "0.1"], edits(), "Forchheimer today, end 0.1 s"),
    "axi_forchGAMG_01": (AXI, ["-endTime", "0.1"],
                         edits(pf="pf { solver GAMG; smoother DIC; tolerance 1e-10; relTol 0; }"),
                         "Forchheimer, GAMG pf only, end 0.1 s"),
    "axi_forchNew_01": (AXI, ["-endTime", "0.1"], edits(**NEW), "Forchheimer new pf, end 0.1 s"),
    "axi_forchNew3_01": (AXI, ["-endTime", "0.1"], edits(pf="fast", ftol=1e-3, minIter=1),
                         "Forchheimer new pf, ForchheimerTolerance 1e-3, end 0.1 s"),
    # Courant limit, fixed end 0.2 s, new pf
    "axi_co05_full":  (AXI, [], edits(co=0.5, **NEW), "maxCo 0.5, new pf, end 0.2 s"),
    "axi_co1_full":   (AXI, [], edits(co=1, **NEW), "maxCo 1, new pf, end 0.2 s"),
    # steady-state stop (end time 0.2 s at most), new pf
    "axi_co02_stop":  (AXI, [], edits(co=0.2, stop=STOP, **NEW), "maxCo 0.2, new pf, stop 0.5 %"),
    "axi_co05_stop":  (AXI, [], edits(co=0.5, stop=STOP, **NEW), "maxCo 0.5, new pf, stop 0.5 %"),
    "axi_co1_stop":   (AXI, [], edits(co=1, stop=STOP, **NEW), "maxCo 1, new pf, stop 0.5 %"),
    "axi_co1_stopOld": (AXI, [], edits(co=1, stop=STOP), "maxCo 1, today's pf, stop 0.5 %"),
    # 3D row 1 (dx 4 / refine 2 mm)
    "3D_ref":         (T3D, [], edits(), "today: maxCo 0.2, PCG pf, end 0.2 s"),
    "3D_co02_stop":   (T3D, [], edits(co=0.2, stop=STOP, **NEW), "maxCo 0.2, new pf, stop 0.5 %"),
    "3D_co05_stop":   (T3D, [], edits(co=0.5, stop=STOP, **NEW), "maxCo 0.5, new pf, stop 0.5 %"),
    "3D_co1_stop":    (T3D, [], edits(co=1, stop=STOP, **NEW), "maxCo 1, new pf, stop 0.5 %"),
}

KEYS = ["name", "case", "what", "rc", "cells", "steps", "cpu", "wall",
        "endTime", "steadyStop", "stopTime", "stopSpread", "found", "Q",
        "QHalvesDiff", "QModel", "pfSolves", "pfIters", "picard", "load", "itU", "guard"]


def extra(case):
    """steadyFlow.dat stop entries and pf solve counts from the log."""
    res = {}
    kv = records.read_steady(case, numbers=False)
    if kv is not None:
        for k in ("steadyStop", "stopTime", "stopSpread", "endTime"):
            res[k] = kv.get(k, "")
    log = os.path.join(case, "log.granularDarcyFoam")
    if os.path.exists(log):
        txt = open(log).read()
        its = [int(x) for x in re.findall(r"Solving for pf,.*No Iterations (\d+)", txt)]
        res["pfSolves"] = len(its)
        res["pfIters"] = sum(its)
        itu = [int(x) for x in re.findall(r"Solving for U[xyz],.*No Iterations (\d+)", txt)]
        nst = len(re.findall(r"^Time = ", txt, flags=re.M))
        res["itU"] = round(sum(itu)/nst, 1) if nst else ""
        pic = [int(x) for x in re.findall(r"Forchheimer\): (\d+) Picard", txt)]
        res["picard"] = round(sum(pic)/len(pic), 2) if pic else ""
        if not res.get("endTime"):
            t = re.findall(r"^Time = ([0-9.e+-]+)", txt, flags=re.M)
            res["endTime"] = t[-1] if t else ""
    return res


def collect(out):
    """Rows of every finished run directory (two run.py may run at once:
    the CSV is rebuilt from the directories, not merged)."""
    rows = []
    allruns = dict(RUNS)
    allruns.update({n: (os.path.join(top, "tutorials", *v[0].split("/")), v[1], v[2], v[3])
                    for n, v in TUTRUNS.items()})
    for n, (src, args, ed, what) in allruns.items():
        case = os.path.join(RUN, n)
        log = os.path.join(case, "log.granularDarcyFoam")
        rcf = os.path.join(case, "rc")
        if not os.path.exists(log):
            continue
        rc = int(open(rcf).read()) if os.path.exists(rcf) else 0
        if "\nEnd\n" not in open(log).read() and not rc:
            continue
        r = dict(name=n, case=os.path.relpath(src, top), what=what)
        txt = open(log).read()
        r["steps"] = len(re.findall(r"^Time = ", txt, flags=re.M))
        m = re.findall(r"ExecutionTime = ([0-9.]+) s  ClockTime = ([0-9.]+) s", txt)
        r["cpu"], r["wall"] = m[-1] if m else ("", "")
        kv = records.read_steady(case, numbers=False)
        if kv is not None:
            for k in ("found", "Q", "QHalvesDiff", "QModel"):
                r[k] = kv.get(k, "")
        cm = os.path.join(case, "log.siloMesh.checkMesh")
        if os.path.exists(cm):
            mm = re.search(r"cells:\s+(\d+)", open(cm).read())
            r["cells"] = mm.group(1) if mm else ""
        r["rc"] = rc
        g = re.search(r"^Stability guard: .* at t = (\S+) s;", txt, flags=re.M)
        r["guard"] = g.group(1) if g else ""
        lf = os.path.join(case, "load")
        if os.path.exists(lf):
            r["load"] = "-".join(open(lf).read().split()[:2])
        r.update(extra(case))
        rows.append(r)
    merge_csv(out, rows, KEYS)



# ---------------------------------------------------------------- tutorials
# Every tutorial at its default settings against the settings before issue
# 12 ("old"): maxCo 0.2, fixed end time 0.2 s without steadyStop, PCG/DIC pf
# at 1e-10 relTol 0 (no pfFinal), ForchheimerTolerance 1e-6 (and the
# solver's default minForchheimerIter 2), U as it was (PBiCGStab/DILU 1e-8
# relTol 0).  The case is made with the tutorial's own siloCase options
# (read from its Allrun), then edited, then the solver runs: the
# tutorials are not changed.
TUTORIALS = ["cylinderBottomDisk/axi", "cylinderBottomDisk/3D", "cylinderLateralDisk",
             "cylinderLateralSlot", "boxBottomSlot/2D", "boxBottomSlot/3D",
             "boxLateralSlot/2D", "boxLateralSlot/3D"]
U_OLD = '"U.*" { solver PBiCGStab; preconditioner DILU; tolerance 1e-8; relTol 0; }'
OLD_EDITS = [
    ("system/controlDict", r"^\s*steadyStop .*\n", ""),
    ("system/controlDict", r"^maxCo\s+.*;", "maxCo           0.2;"),
    ("system/controlDict", r"^maxAlphaCo\s+.*;", "maxAlphaCo      0.2;"),
    ("system/fvSolution", r"^\s*pf \{.*\}\n\s*pfFinal \{.*\}",
     "    pf { solver PCG; preconditioner DIC; tolerance 1e-10; relTol 0; }"),
    ("system/fvSolution", r'^\s*"U\.\*" \{.*\}.*$', "    " + U_OLD),
    # p_rgh without the mesh's coarsest GAMG level (OpenFOAM's default 10)
    ("system/fvSolution", r"^\s*p_rgh \{.*\}",
     "    p_rgh { solver GAMG; smoother DIC; tolerance 1e-8; relTol 0.01; }"),
    ("constant/gasProperties", r"^ForchheimerTolerance\s+.*;", "ForchheimerTolerance 1e-6;"),
    ("constant/gasProperties", r"^minForchheimerIter\s+.*\n", ""),
]


def tutorial_options(tut):
    """The tutorial's folder, and dx, refine and the siloCase options of
    its Allrun."""
    d = os.path.join(top, "tutorials", *tut.split("/"))
    return d, tutorial_allrun_options(d)


def run_tut(name, tut, extra, ed, what):
    """Make the tutorial's case with siloCase (its options + extra), apply
    the regex edits ed [(file, pattern, replacement)], run the solver."""
    import shutil, subprocess, time
    src, opts = tutorial_options(tut)
    case = os.path.join(RUN, name)
    shutil.rmtree(case, ignore_errors=True)
    os.makedirs(RUN, exist_ok=True)
    with open(os.path.join(RUN, name + ".siloCase.log"), "w") as f:
        rc = subprocess.run(["siloCase", "-case", case] + opts + list(extra),
                            stdout=f, stderr=subprocess.STDOUT).returncode
    if rc:
        print(name, "siloCase failed", flush=True)
        return
    for fn, pat, rep in ed:
        p = os.path.join(case, fn)
        t = open(p).read()
        t = re.sub(pat, rep, t, flags=re.M)
        open(p, "w").write(t)
    load = os.getloadavg()[0]
    t0 = time.time()
    with open(os.path.join(case, "log.granularDarcyFoam"), "w") as f:
        rc = subprocess.run(["granularDarcyFoam", "-case", case], stdout=f,
                            stderr=subprocess.STDOUT).returncode
    open(os.path.join(case, "rc"), "w").write(f"{rc}\n")
    open(os.path.join(case, "load"), "w").write(
        f"{load:.1f} {os.getloadavg()[0]:.1f} {time.time() - t0:.1f}\n")
    print(name, "exit", rc, flush=True)


def tut_name(tut, kind):
    return "tut_" + tut.replace("/", "_") + "_" + kind


TUTRUNS = {}
for _t in TUTORIALS:
    TUTRUNS[tut_name(_t, "old")] = (_t, [], OLD_EDITS, "old: maxCo 0.2, PCG pf, FT 1e-6, end 0.2 s")
    TUTRUNS[tut_name(_t, "default")] = (_t, [], [], "default: steadyStop, GAMG pf, FT 3e-2")
# the Courant study of every tutorial: its defaults with -maxCo 0.2 / 0.35 /
# 0.5 / 1 (maxAlphaCo follows), against "old" (co02 is "default" for the
# tutorials whose Allrun sets no -maxCo: post.py takes default when co02 is
# missing)
for _t in TUTORIALS:
    for _k, _c in (("co02", "0.2"), ("co035", "0.35"), ("co05", "0.5"), ("co1", "1")):
        TUTRUNS[tut_name(_t, _k)] = (_t, ["-maxCo", _c], [], "default, maxCo " + _c)
# the U solve (validation/scaling): today's template U (relTol 0, "pre"),
# relTol 1e-3 ("urel"), and with pfFinal relTol 1e-3 too ("urelpf")
U_REL = '"U.*" { solver PBiCGStab; preconditioner DILU; tolerance 1e-8; relTol 1e-3; }'
PF_REL = ("    pf { solver GAMG; smoother DIC; tolerance 1e-10; relTol 0.05; }\n"
          "    pfFinal { solver GAMG; smoother DIC; tolerance 1e-10; relTol 1e-3; }")
for _t in ("cylinderBottomDisk/axi", "cylinderBottomDisk/3D"):
    _u = ("system/fvSolution", r'^\s*"U\.\*" \{.*\}.*$', "    " + U_OLD)
    _r = ("system/fvSolution", r'^\s*"U\.\*" \{.*\}.*$', "    " + U_REL)
    _p = ("system/fvSolution", r"^\s*pf \{.*\}\n\s*pfFinal \{.*\}", PF_REL)
    TUTRUNS[tut_name(_t, "pre")] = (_t, [], [_u], "default before the U change (U relTol 0)")
    TUTRUNS[tut_name(_t, "urel")] = (_t, [], [_r], "default, U relTol 1e-3")
    TUTRUNS[tut_name(_t, "urelpf")] = (_t, [], [_r, _p], "default, U relTol 1e-3, pfFinal relTol 1e-3")
# dilatancy on (the axi tutorial has it by default; here a 3D one too)
for _t in ("cylinderBottomDisk/3D",):
    TUTRUNS[tut_name(_t, "dilOld")] = (_t, ["-dilatancy", "PailhaPouliquen"], OLD_EDITS,
                                       "old, dilatancy PailhaPouliquen")
    TUTRUNS[tut_name(_t, "dilDefault")] = (_t, ["-dilatancy", "PailhaPouliquen"], [],
                                           "default, dilatancy PailhaPouliquen")
for _t in ("cylinderBottomDisk/axi",):
    TUTRUNS[tut_name(_t, "noDilOld")] = (_t, ["-dilatancy", "none"], OLD_EDITS,
                                         "old, dilatancy none")
    TUTRUNS[tut_name(_t, "noDilDefault")] = (_t, ["-dilatancy", "none"], [],
                                             "default, dilatancy none")

# the gas model's cost on the main job as it is (dilatant, Macdonald): dry,
# Darcy and Forchheimer, to a fixed 0.1 s without steadyStop ("gasFix")
# and to their steady stop ("gasStop")
for _g in ("none", "Darcy", "Forchheimer"):
    TUTRUNS[tut_name("cylinderBottomDisk/axi", "gasFix" + _g)] = (
        "cylinderBottomDisk/axi", ["-gasModel", _g, "-endTime", "0.1"],
        [("system/controlDict", r"^\s*steadyStop .*\n", "")],
        f"default, gasModel {_g}, fixed end 0.1 s")
    TUTRUNS[tut_name("cylinderBottomDisk/axi", "gasFixFT3" + _g)] = (
        "cylinderBottomDisk/axi", ["-gasModel", _g, "-endTime", "0.1"],
        [("system/controlDict", r"^\s*steadyStop .*\n", ""),
         ("constant/gasProperties", r"^ForchheimerTolerance\s+.*;",
          "ForchheimerTolerance 1e-3;")],
        f"default, gasModel {_g}, fixed end 0.1 s, ForchheimerTolerance 1e-3")
    TUTRUNS[tut_name("cylinderBottomDisk/axi", "gasStop" + _g)] = (
        "cylinderBottomDisk/axi", ["-gasModel", _g], [],
        f"default, gasModel {_g}, steady stop")

# the second pf study (validation/scaling, "pf solver settings (second
# study)"): the template as it is ("s2tmpl") against one pf setting of that
# study ("s2<setting>"), run back to back:
#   validation/timeToAnswer/run.py tut_cylinderBottomDisk_axi_s2tmpl tut_cylinderBottomDisk_axi_s2pfRel2 ...
PF2 = {
    "pfRel2": ("    pf { solver GAMG; smoother DIC; tolerance 1e-10; relTol 0.2; }\n"
               "    pfFinal { solver GAMG; smoother DIC; tolerance 1e-10; relTol 1e-3; }"),
    "pfRel2NC100": ("    pf { solver GAMG; smoother DIC; tolerance 1e-10; relTol 0.2; nCellsInCoarsestLevel 100; }\n"
                    "    pfFinal { solver GAMG; smoother DIC; tolerance 1e-10; relTol 1e-3; nCellsInCoarsestLevel 100; }"),
    "pfRel2NC500": ("    pf { solver GAMG; smoother DIC; tolerance 1e-10; relTol 0.2; nCellsInCoarsestLevel 500; }\n"
                    "    pfFinal { solver GAMG; smoother DIC; tolerance 1e-10; relTol 1e-3; nCellsInCoarsestLevel 500; }"),
    "pfRel2NC250": ("    pf { solver GAMG; smoother DIC; tolerance 1e-10; relTol 0.2; nCellsInCoarsestLevel 250; }\n"
                    "    pfFinal { solver GAMG; smoother DIC; tolerance 1e-10; relTol 1e-3; nCellsInCoarsestLevel 250; }"),
    "pfNC500": ("    pf { solver GAMG; smoother DIC; tolerance 1e-10; relTol 0.05; nCellsInCoarsestLevel 500; }\n"
                "    pfFinal { solver GAMG; smoother DIC; tolerance 1e-10; relTol 1e-3; nCellsInCoarsestLevel 500; }"),
}
for _t in ("cylinderBottomDisk/axi", "cylinderBottomDisk/3D", "cylinderLateralDisk",
           "boxBottomSlot/3D", "boxLateralSlot/3D"):
    for _r in ("", "_r2", "_r3", "_r4", "_r5"):   # repeats (_r2, _r4 in the reverse order)
        TUTRUNS[tut_name(_t, "s2tmpl" + _r)] = (_t, [], [], "default (second pf study, template)")
        for _k, _v in PF2.items():
            TUTRUNS[tut_name(_t, "s2" + _k + _r)] = (
                _t, [], [("system/fvSolution", r"^\s*pf \{.*\}\n\s*pfFinal \{.*\}", _v)],
                "default, pf " + _k + " (second pf study)")


def main(argv):
    out = os.path.join(here, "results.csv")
    if argv[:1] == ["-list"]:
        for k, v in RUNS.items():
            print(f"{k:18s} {v[3]}")
        for k, v in TUTRUNS.items():
            print(f"{k:40s} {v[3]}")
        return
    if argv[:1] == ["-collect"]:
        collect(out)
        return
    if argv[:1] == ["-tutorials"]:
        kinds = argv[1:] or ["old", "default"]
        for n, (tut, extra_, ed, what) in TUTRUNS.items():
            if any(n.endswith("_" + k) for k in kinds):
                run_tut(n, tut, extra_, ed, what)
                collect(out)
        return
    names = argv or list(RUNS)
    for n in names:
        if n in TUTRUNS:
            run_tut(n, *TUTRUNS[n])
            collect(out)
            continue
        src, args, ed, what = RUNS[n]
        case = os.path.join(RUN, n)
        run_tutorial(src, case, ed, args,
                     dict(name=n, case=os.path.relpath(src, top), what=what))
        collect(out)


if __name__ == "__main__":
    main(sys.argv[1:])
