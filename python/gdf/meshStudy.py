"""gdf.meshStudy: the mesh-convergence study of any siloCase case
(bin/siloMeshStudy).

The meshes refine dx (and -refine, the orifice cell size, where the case
has one) by one constant ratio r.  The first mesh runs from rest to its
steady stop; each finer one starts from the steady state of the one
before, mapped onto it with OpenFOAM's mapFieldsPar (-consistent: same
silo, same patch names), and runs to its own steady stop.  The study stops when the
two finest meshes agree to a tolerance (at least three meshes, for the
order), or at a maximum number of meshes or cells, and reports the
observed order, the Richardson limit and the fine-mesh GCI, or says why
the meshes are not in the asymptotic range (gdf.convergence.assess).
"""
import csv
import math
import os
import re
import shutil
import sys
import time

from . import case as gcase
from . import cli, convergence, plots, records, tools
from . import siloCase as sc

USAGE = """\
Usage: siloMeshStudy [OPTIONS] [-tutorial DIR | -case DIR | -- SILOCASE OPTIONS]

The steady Q of a siloCase case on a sequence of meshes refined by a
constant ratio, each finer mesh started from the coarser one's steady
state (mapFieldsPar), until the two finest agree; the observed order, the
Richardson limit and the GCI (Celik et al. 2008, J. Fluids Eng. 130,
078001), beside the analytical model (Eq. 23).

The case (one of)
  -tutorial DIR     a siloCase tutorial (its Allrun -prepare makes the case
                    and records its siloCase command line)
                    [tutorials/cylinderBottomDisk/axi]
  -case DIR         an existing siloCase case (the command line in its
                    system/siloParameters)
  -- OPTIONS        a siloCase command line (everything after --)
Meshes
  -r <ratio>        refinement ratio of dx and -refine, > 1 [1.41421356
                    (sqrt 2); 2 halves the cells at each step]
  -dx <mm>          cell size of the first (coarsest) mesh [the case's dx
                    times r: the case's own mesh is the second]
  -refine <mm>      orifice cell size of the first mesh [the case's
                    refine/dx times -dx; a case without -refine keeps
                    siloMesh's default, dx/2]
  -maxMeshes <n>    at most n meshes, >= 3 [4]
  -maxCells <n>     no mesh above n cells (estimated from the previous
                    one, cells r^3 in 3D, r^2 in axi and 2D) [100000]
Stop and verdict
  -tolerance <f>    stop when the two finest Q agree to f (relative), from
                    the third mesh on [0.02]
  -maxTime <s>      simulated time allowed per mesh (-endTime and
                    -writeInterval of each case) [the case's own endTime
                    and writeInterval: its own mesh gives its own Q]; each
                    run ends at its steady stop (orificeMassFlow steadyStop)
  -mapMethod <name> how a finer mesh takes the coarser state (mapFieldsPar
                    -mapMethod): mapNearest | cellVolumeWeight |
                    correctedCellVolumeWeight [mapNearest: the same steady
                    Q as cellVolumeWeight to 2e-4 on the 3D row 1 at 63k
                    cells, in 0.1 of its mapping time]
  -stopTolerance <f>  each mesh's steadyStop tolerance at most f [0.002]:
                    the Q of a study must be known better than its steps
                    (the case's own 0.5 % moved the 3D row 1 limit by 1.7 %)
  -windowFraction <f>  steadyStop windowFraction of the mapped starts, in
                    (0, 1) [0.25]: their transient is short (siloSweep's
                    continued points use the same)
  -order <lo,hi>    the band of a believable observed order [0.5,3]
  -ratioTol <f>     GCI ratio check tolerance, four meshes or more [0.25]
  -refineOnly       keep dx (the case's, or -dx) and refine only the
                    orifice cells (-refine) by r: the graded meshes of the
                    tutorials converge this way at a fraction of the cells
                    (the study's h is then the orifice cell size)
  -parallel         run each mesh on 2 MPI ranks (decomposePar with the
                    case's decomposeParDict, reconstructPar -latestTime for
                    the next mesh's mapped start)
  -compare          also run every mapped mesh from rest, right after it:
                    the steady Q must not depend on the start; the wall
                    times say what the mapped start saves
  -plan             print the meshes (dx, refine) and whether siloCase
                    accepts each, and stop
Output
  -dir <dir>        run directory [run/siloMeshStudy]

Writes DIR/meshStudy.csv (one row per run: mesh, dx, refine, cells, start,
Q, the model's Q, steady stop, simulated time, steps, wall times of the
case, the mapping and the solver, the 1-minute load average before the
run; the verdict as '#' lines at the end) and DIR/meshStudy.png (Q against dx, the
extrapolation with the GCI and the analytical Eq. 23 line).

Examples
  siloMeshStudy -dx 2                          # the main tutorial, from 2 mm
  siloMeshStudy -tutorial tutorials/cylinderBottomDisk/3D
  siloMeshStudy -case run/mySilo -r 2 -maxMeshes 3
  siloMeshStudy -dir run/study -- -L 60 -H 150 -D 10 -variant axi -Qair 2e-4
"""

# The state a finer mesh starts from: the solved fields, the transported
# solid fraction and the lagged dilation of a dilatant case (both read if
# present), and p, whose presence in 0/ tells the solver that p_rgh is a
# state to keep, not one to replace by the hydrostatic start
# (createFields.H).  phi is not mapped: the solver rebuilds it from U.
STATE_FIELDS = ("U", "p_rgh", "p", "alpha.grains", "pf", "grainFraction",
                "dilatation", "tensionDilatation")
# Options the study sets on every mesh's siloCase command line (and
# endTime, writeInterval with -maxTime)
STUDY_SET = ("case", "clean", "continue", "dx", "refine", "steadyStop")


class StudyError(Exception):
    pass


def h(x):
    """The mesh size a row's convergence is measured in: dx, or the
    orifice cell size of a -refineOnly study."""
    return x.get("h", x["dx"])


def run(cmd, cwd, log):
    """cmd in cwd, output to cwd/log (gdf.tools.run); wall time [s];
    StudyError if it fails."""
    t0 = time.time()
    try:
        tools.run(cmd, cwd, log, check=True)
    except tools.ToolError as err:
        raise StudyError(str(err))
    return time.time() - t0


def option(argv, name, default=None):
    """The value of -name in a siloCase argv (the last one given)."""
    v = default
    for k, val in sc.option_list(argv):
        if k == name:
            v = val
    return v


def source_command(o, rest, rd):
    """The siloCase command line of the case the study is about, and where
    it came from."""
    if rest is not None:
        if o["case"] or o["tutorial"]:
            raise StudyError("give one of -tutorial, -case and -- OPTIONS")
        return list(rest), "siloCase " + " ".join(rest)
    if o["case"]:
        if o["tutorial"]:
            raise StudyError("give one of -tutorial, -case and -- OPTIONS")
        case = os.path.abspath(o["case"])
        try:
            return sc.recorded_command(case), os.path.relpath(case)
        except sc.CaseError as err:
            raise StudyError("-case %s: %s" % (o["case"], err))
    tut = os.path.abspath(o["tutorial"] or os.path.join(
        sc.TOP, "tutorials", "cylinderBottomDisk", "axi"))
    if not os.path.exists(os.path.join(tut, "Allrun")):
        raise StudyError("-tutorial %s: no Allrun there" % tut)
    src = os.path.join(rd, "source")
    shutil.rmtree(src, ignore_errors=True)
    shutil.copytree(tut, src, symlinks=True)
    tools.run(["./Allclean"], src)
    run(["./Allrun", "-prepare"], src, "log.Allrun.prepare")
    try:
        argv = sc.recorded_command(src)
    except sc.CaseError as err:
        raise StudyError("-tutorial %s: %s" % (tut, err))
    return argv, os.path.relpath(tut, sc.TOP) if tut.startswith(sc.TOP) \
        else tut


def clip_field(path, lo, hi):
    """Clip the values of the nonuniform scalar lists of an ASCII field
    file to [lo, hi]; returns (number clipped, largest excess)."""
    text = open(path).read()
    count, excess = 0, 0.0

    def clip(m):
        nonlocal count, excess
        vals = m.group(2).split()
        out = []
        for v in vals:
            x = float(v)
            if x < lo or x > hi:
                count += 1
                excess = max(excess, lo - x, x - hi)
                v = repr(min(max(x, lo), hi))
            out.append(v)
        return m.group(1) + "\n".join(out) + m.group(3)
    new = re.sub(r"(nonuniform\s+List<scalar>\s*\d+\s*\()([^)]*)(\))", clip,
                 text)
    if count:
        open(path, "w").write(new)
    return count, excess


MAP_METHODS = ("mapNearest", "cellVolumeWeight", "correctedCellVolumeWeight")


def map_state(src, dst, method="mapNearest"):
    """The latest state of case src mapped onto case dst's 0/ with
    OpenFOAM's mapFieldsPar -consistent: the same silo and patch names
    (matched by name: gmsh orders the patches differently from one mesh
    to the next, which mapFields -consistent refuses).  method: each cell
    takes the nearest source cell's state (mapNearest), or the
    source cells' overlap-weighted mean (cellVolumeWeight); the patches
    are mapped by face-area weights (v1912's mapNearestAMI crashes on the
    wedge).  Only STATE_FIELDS are mapped; alpha.grains is clipped to
    [0, 1], the start-up check's range for a field not written by the
    solver (MULES leaves up to 1 + 1e-4 in the written fields).  Returns
    the wall time and a note."""
    zero = os.path.join(dst, "0")
    before = set(os.listdir(zero))
    wall = run(["mapFieldsPar", src, "-consistent", "-sourceTime", "latestTime",
                "-mapMethod", method, "-patchMapMethod", "faceAreaWeightAMI",
                "-fields", "(%s)" % " ".join(STATE_FIELDS)],
               dst, "log.mapFields")
    log = open(os.path.join(dst, "log.mapFields")).read()
    mapped = re.findall(r"^\s+(?:interpolating onto existing|creating new) "
                        r"field (\S+)", log, flags=re.M)
    for f in set(os.listdir(zero)) - before:
        if f not in STATE_FIELDS:
            os.remove(os.path.join(zero, f))
    missing = [f for f in ("U", "p_rgh", "p", "alpha.grains") if f not in mapped]
    if missing:
        raise StudyError("mapFieldsPar in %s did not map %s (see log.mapFields)"
                         % (dst, " ".join(missing)))
    n, ex = clip_field(os.path.join(zero, "alpha.grains"), 0.0, 1.0)
    kept = [f for f in STATE_FIELDS if f in mapped]
    note = "mapped %s" % " ".join(kept)
    if n:
        note += "; alpha.grains clipped to [0, 1] in %d cells (by %.2g at most)" \
            % (n, ex)
    with open(os.path.join(dst, "log.mapFields"), "a") as f:
        f.write("siloMeshStudy: %s\n" % note)
    return wall, note


MPI = ["mpirun", "-np", "2", "--allow-run-as-root", "--oversubscribe",
       "--mca", "mpi_yield_when_idle", "1"]


def solve(case, parallel=False):
    """Run the solver in case to its steady stop (on 2 ranks with
    parallel: decomposed first, its latest time reconstructed after); the
    steady record, the wall time (decomposition and reconstruction
    included), the time steps and the load average before it."""
    load = os.getloadavg()[0]
    if parallel:
        dd = os.path.join(case, "system", "decomposeParDict")
        txt = open(dd).read()
        open(dd, "w").write(re.sub(r"^numberOfSubdomains\s+\d+;",
                                   "numberOfSubdomains 2;", txt, flags=re.M))
        wall = run(["decomposePar", "-force"], case, "log.decomposePar")
        wall += run(MPI + ["granularDarcyFoam", "-parallel"], case,
                    "log.granularDarcyFoam")
        wall += run(["reconstructPar", "-latestTime"], case,
                    "log.reconstructPar")
    else:
        wall = run(["granularDarcyFoam"], case, "log.granularDarcyFoam")
    log = open(os.path.join(case, "log.granularDarcyFoam")).read()
    sf = records.read_steady(case)
    if not sf or "Q" not in sf:
        raise StudyError("no steady record in %s" % case)
    if re.search(r"^Hydrostatic initialisation", log, flags=re.M) and \
            os.path.exists(os.path.join(case, "log.mapFields")):
        raise StudyError("%s: the solver replaced the mapped p_rgh by the "
                         "hydrostatic start" % case)
    steps = len(re.findall(r"^Time = ", log, flags=re.M))
    return sf, wall, steps, load


def stop_spec(spec, tol):
    """The case's -steadyStop entries (k=v,...) with its tolerance at most
    tol: the three Q of a study must be known better than their steps
    (the 3D row 1 at the template's 0.5 %: limit -15.1 % mapped, -16.8 %
    from rest; at 0.2 %: -15.3 %, mapped and from rest within 0.08 %)."""
    kv = [x.split("=", 1) for x in spec.split(",") if "=" in x]
    have = [float(v) for k, v in kv if k == "tolerance"]
    if have and have[-1] <= tol:
        return spec
    kv = [(k, v) for k, v in kv if k != "tolerance"] + [("tolerance", "%g" % tol)]
    return ",".join("%s=%s" % x for x in kv)


def make(base, case, dx, refine, tmax, stop):
    """One mesh's case through siloCase; its cell count and wall time."""
    shutil.rmtree(case, ignore_errors=True)
    os.makedirs(case)
    argv = base + ["-dx", "%.6g" % dx] \
        + (["-refine", "%.6g" % refine] if refine else []) \
        + (["-endTime", "%g" % tmax, "-writeInterval", "%g" % tmax]
           if tmax else []) \
        + (["-steadyStop", stop] if stop else []) + ["-case", case]
    wall = run([os.path.join(sc.TOP, "bin", "siloCase")] + argv, case,
               "log.siloCase")
    return sc.mesh_cells(case), wall


def row_text(r):
    return ("mesh %d: dx %.4g mm%s, %d cells, %s: Q %.6g kg/s (model %+.2f %%), "
            "steady %s at %.4g s, %d steps, wall %.1f s"
            % (r["mesh"], r["dx"], " refine %.4g" % r["refine"] if r["refine"]
               else "", r["cells"], r["start"], r["Q"],
               100*(r["Q"]/r["QModel"] - 1), r["steadyStop"], r["tEnd"],
               r["steps"], r["wall"]))


def parse(argv):
    rest = None
    if "--" in argv:
        k = argv.index("--")
        argv, rest = argv[:k], argv[k + 1:]
    o, _ = cli.parse(argv, dict(
        tutorial=(str, None), case=(str, None),
        dir=(str, os.path.join(sc.TOP, "run", "siloMeshStudy")),
        r=(float, math.sqrt(2)), dx=(float, None), refine=(float, None),
        maxMeshes=(int, 4), maxCells=(int, 100000), tolerance=(float, 0.02),
        maxTime=(float, None), windowFraction=(float, 0.25),
        stopTolerance=(float, 0.002),
        order=(str, "0.5,3"), ratioTol=(float, 0.25),
        mapMethod=(str, "mapNearest")),
        ("compare", "plan", "refineOnly", "parallel"),
        USAGE)
    try:
        band = tuple(float(x) for x in o["order"].split(","))
    except ValueError:
        band = ()
    if len(band) != 2 or not 0 < band[0] < band[1]:
        raise cli.UsageError("-order %s: two orders lo,hi with 0 < lo < hi"
                             % o["order"])
    o["order"] = band
    if o["mapMethod"] not in MAP_METHODS:
        raise cli.UsageError("-mapMethod %s unknown; valid: %s"
                             % (o["mapMethod"], " | ".join(MAP_METHODS)))
    checks = [("r", o["r"] > 1, "valid range (1, inf)"),
              ("maxMeshes", o["maxMeshes"] >= 3, "valid range [3, inf)"),
              ("maxCells", o["maxCells"] > 0, "valid range (0, inf)"),
              ("tolerance", 0 < o["tolerance"] < 1, "valid range (0, 1)"),
              ("maxTime", o["maxTime"] is None or o["maxTime"] > 0,
               "valid range (0, inf)"),
              ("windowFraction", 0 < o["windowFraction"] < 1,
               "valid range (0, 1)"),
              ("stopTolerance", 0 < o["stopTolerance"] < 1,
               "valid range (0, 1)"),
              ("ratioTol", o["ratioTol"] > 0, "valid range (0, inf)"),
              ("dx", o["dx"] is None or o["dx"] > 0, "valid range (0, inf) mm"),
              ("refine", o["refine"] is None or o["refine"] > 0,
               "valid range (0, inf) mm")]
    for k, ok, rng in checks:
        if not ok:
            raise cli.UsageError("-%s %s: %s" % (k, o[k], rng))
    return o, rest


def main(argv=None):
    argv = sys.argv[1:] if argv is None else argv
    try:
        o, rest = parse(argv)
    except cli.UsageError as err:
        sys.stderr.write("siloMeshStudy: %s (see -help)\n" % err)
        return 2
    rd = os.path.abspath(o["dir"])
    os.makedirs(rd, exist_ok=True)
    t_study = time.time()
    try:
        src, where = source_command(o, rest, rd)
        rows, verdict = study(o, src, where, rd)
    except (StudyError, sc.CaseError) as err:
        sys.stderr.write("siloMeshStudy: error: %s\n" % err)
        return 1
    if verdict is None:           # -plan
        return 0
    write_csv(rd, rows, verdict)
    plot(rd, rows, verdict, where)
    print("siloMeshStudy: study wall time %.1f s" % (time.time() - t_study))
    return 0


def study(o, src, where, rd):
    r = o["r"]
    try:
        c, meshargs = sc.parse_args(src)
        _, _, par = sc.derive(c, meshargs)
    except sc.CaseError as err:
        raise StudyError("the case's siloCase command line: %s" % err)
    base = sc.merge_options(src, [], drop=STUDY_SET + (
        ("endTime", "writeInterval") if o["maxTime"] else ()))
    dxCase = float(option(src, "dx", "3"))     # siloMesh's default dx
    rfCase = option(src, "refine")
    if o["refineOnly"]:
        dx0 = o["dx"] if o["dx"] is not None else dxCase
        if o["refine"] is not None:
            rf0 = o["refine"]
        elif rfCase is not None:
            rf0 = float(rfCase)*r
        else:
            raise StudyError("-refineOnly: the case has no -refine; give "
                             "-refine")
    else:
        dx0 = o["dx"] if o["dx"] is not None else dxCase*r
        if o["refine"] is not None:
            rf0 = o["refine"]
        else:
            rf0 = float(rfCase)/dxCase*dx0 if rfCase is not None else None
    if rf0 is not None and rf0 > dx0:
        raise StudyError("-refine %g: valid range (0, dx = %g] mm" % (rf0, dx0))
    dim = 3 if par["variant"] == "3D" else 2
    stopSpec = stop_spec(option(src, "steadyStop", ""), o["stopTolerance"])
    mappedStop = (stopSpec + "," if stopSpec else "") + \
        "windowFraction=%g" % o["windowFraction"]
    print("siloMeshStudy: %s (%s)" % (gcase.describe(dict(
        par, analytical=None, permeabilityCoeffs=None)), where))
    print("siloMeshStudy: " + par["model"])
    print("siloMeshStudy: meshes %s / r^k, r %.6g; stop when the two "
          "finest agree to %g %% (at least 3 meshes, at most %d, %d cells)%s"
          % ("dx %g mm, refine %g mm" % (dx0, rf0) if o["refineOnly"] else
             "dx %g mm%s" % (dx0, ", refine %g mm" % rf0 if rf0 else ""), r,
             100*o["tolerance"], o["maxMeshes"], o["maxCells"],
             "; 2 MPI ranks" if o["parallel"] else ""), flush=True)
    dxr = 1.0 if o["refineOnly"] else r       # dx's ratio
    # cells per step: r^dim refining everything, about r^(dim-1) for the
    # orifice cells alone (the graded 3D cylinder: 1.5-1.65 at r sqrt 2)
    growth = r**(dim - 1) if o["refineOnly"] else r**dim
    if o["plan"]:
        for k in range(o["maxMeshes"]):
            dx, rf = dx0/dxr**k, rf0/r**k if rf0 else None
            argv = base + ["-dx", "%.6g" % dx] + \
                (["-refine", "%.6g" % rf] if rf else [])
            try:
                sc.derive(*sc.parse_args(argv))
                ok = "siloCase accepts it"
            except sc.CaseError as err:
                ok = "siloCase refuses it: %s" % err
            print("plan: mesh %d: dx %.6g mm%s (%s)"
                  % (k, dx, ", refine %.6g mm" % rf if rf else "", ok))
        return [], None
    rows, stopWhy = [], ""
    for k in range(o["maxMeshes"]):
        dx = float("%.6g" % (dx0/dxr**k))     # as siloCase is given it
        rf = float("%.6g" % (rf0/r**k)) if rf0 else None
        if rows and rows[-1]["cells"]*growth > o["maxCells"]:
            stopWhy = ("the next mesh (dx %.4g mm, about %d cells) is over "
                       "-maxCells %d" % (dx, rows[-1]["cells"]*growth,
                                         o["maxCells"]))
            break
        name = "mesh%d_dx%.4g" % (k, dx) + \
            ("_refine%.4g" % rf if o["refineOnly"] else "")
        case = os.path.join(rd, name)
        prev = [x for x in rows if x["start"] != "rest (comparison)"]
        cells, wcase = make(base, case, dx, rf, o["maxTime"],
                            mappedStop if k else stopSpec)
        if cells > o["maxCells"]:
            stopWhy = "mesh %d (dx %.4g mm) has %d cells, over -maxCells %d" \
                % (k, dx, cells, o["maxCells"])
            shutil.rmtree(case, ignore_errors=True)
            break
        wmap, note = 0.0, ""
        if k:
            wmap, note = map_state(prev[-1]["path"], case, o["mapMethod"])
        sf, wsolve, steps, load = solve(case, o["parallel"])
        row = dict(mesh=k, dx=dx, refine=rf or "", cells=cells,
                   h=rf if o["refineOnly"] else dx,
                   start="mapped from mesh %d" % (k - 1) if k else "rest",
                   Q=sf["Q"], QModel=sf.get("QModel", float("nan")),
                   steadyStop=sf.get("steadyStop", ""),
                   tEnd=sf.get("endTime", float("nan")), steps=steps,
                   wallCase=wcase, wallMap=wmap, wallSolver=wsolve,
                   wall=wmap + wsolve, load=load, path=case, note=note)
        rows.append(row)
        print(row_text(row), flush=True)
        if note:
            print("    " + note)
        if k and o["compare"]:
            rcase = case + "_rest"
            rcells, rwc = make(base, rcase, dx, rf, o["maxTime"], stopSpec)
            rsf, rws, rsteps, rload = solve(rcase, o["parallel"])
            rrow = dict(row, start="rest (comparison)", Q=rsf["Q"],
                        QModel=rsf.get("QModel", float("nan")),
                        steadyStop=rsf.get("steadyStop", ""),
                        tEnd=rsf.get("endTime", float("nan")), steps=rsteps,
                        wallCase=rwc, wallMap=0.0, wallSolver=rws, wall=rws,
                        load=rload, path=rcase, note="")
            rows.append(rrow)
            print(row_text(rrow))
            print("    mapped against from rest: Q %+.3f %%, wall %.1f / %.1f s "
                  "(%.2f), steps %d / %d" % (100*(row["Q"]/rrow["Q"] - 1),
                                             row["wall"], rrow["wall"],
                                             row["wall"]/rrow["wall"],
                                             row["steps"], rrow["steps"]),
                  flush=True)
        main_rows = [x for x in rows if x["start"] != "rest (comparison)"]
        if len(main_rows) >= 3:
            d = main_rows[-1]["Q"]/main_rows[-2]["Q"] - 1
            if abs(d) <= o["tolerance"]:
                stopWhy = ("converged: the two finest agree to %.2f %% "
                           "(tolerance %g %%)" % (100*d, 100*o["tolerance"]))
                break
    main_rows = [x for x in rows if x["start"] != "rest (comparison)"]
    if not stopWhy:
        stopWhy = "-maxMeshes %d reached" % o["maxMeshes"]
    verdict, lines = summarize(main_rows, stopWhy, o["tolerance"], o["order"],
                               o["ratioTol"],
                               float(rfCase) if o["refineOnly"] and rfCase
                               else dxCase)
    for ln in lines:
        print(ln)
    return rows, verdict


def summarize(rows, stopWhy, tol, band, ratioTol, dxCase=None):
    """The verdict on the study's meshes rows (dicts with mesh, dx, cells,
    Q, QModel; coarse to fine) and the lines that say it."""
    lines = []
    if len(rows) >= 2:
        d = rows[-1]["Q"]/rows[-2]["Q"] - 1
        if abs(d) > tol:
            stopWhy += "; NOT converged: the two finest differ by %.2f %% " \
                "(tolerance %g %%)" % (100*d, 100*tol)
    lines.append("siloMeshStudy: stopped: " + stopWhy)
    unsteady = [str(x["mesh"]) for x in rows if x.get("steadyStop") == "no"]
    if unsteady:
        lines.append("siloMeshStudy: mesh%s %s did not reach the steady stop "
                     "by the end time: its Q is not known to the stop's "
                     "tolerance (-maxTime)" % ("es" if len(unsteady) > 1
                                               else "", ", ".join(unsteady)))
    v = dict(stop=stopWhy, asymptotic=False, note="", p=float("nan"),
             pCoarse=float("nan"), fExt=float("nan"), gciFine=float("nan"),
             gciRatio=float("nan"))
    if len(rows) < 3:
        v["note"] = "fewer than three meshes: no order, no limit"
    else:
        v.update(convergence.assess([h(x) for x in rows],
                                    [x["Q"] for x in rows], band, ratioTol))
    qm = rows[0]["QModel"] if rows else float("nan")
    fine = min(rows, key=h) if rows else None
    if v["asymptotic"]:
        lines.append("siloMeshStudy: %s%s; Richardson limit Q %.6g kg/s "
                     "(model %+.2f %%); GCI of the finest mesh %.2g %%"
                     % (v["note"], "" if math.isnan(v["gciRatio"]) else
                        " (GCI ratio check %.3g; order of the next three "
                        "meshes %.3g)" % (v["gciRatio"], v["pCoarse"]),
                        v["fExt"], 100*(v["fExt"]/qm - 1), 100*v["gciFine"]))
        for x in rows:
            lines.append("    mesh %d (dx %.4g mm%s, %d cells): %+.2f %% from "
                         "the limit%s" % (
                             x["mesh"], x["dx"], ", refine %.4g mm"
                             % x["refine"] if x.get("refine") else "",
                             x["cells"], 100*(x["Q"]/v["fExt"] - 1),
                             " (the case's own mesh)" if dxCase and
                             abs(h(x) - dxCase) < 1e-6*dxCase else ""))
    elif fine:
        orders = ""
        if not math.isnan(v["p"]):
            orders = "; observed order of the three finest %.3g" % v["p"]
            if not math.isnan(v["pCoarse"]):
                orders += ", of the next three %.3g" % v["pCoarse"]
        lines.append("siloMeshStudy: %s: no extrapolation, no GCI%s; the "
                     "finest mesh's Q is %.6g kg/s (model %+.2f %%)"
                     % (v["note"], orders, fine["Q"],
                        100*(fine["Q"]/qm - 1)))
    return v, lines


KEYS = ["mesh", "dx", "refine", "cells", "start", "Q", "QModel", "steadyStop",
        "tEnd", "steps", "wallCase", "wallMap", "wallSolver", "wall", "load"]


def write_csv(rd, rows, v):
    f = os.path.join(rd, "meshStudy.csv")
    with open(f, "w", newline="") as out:
        w = csv.DictWriter(out, fieldnames=KEYS, extrasaction="ignore")
        w.writeheader()
        for r in rows:
            w.writerow(dict(r, **{k: "%.10g" % r[k] for k in (
                "dx", "refine", "wallCase", "wallMap", "wallSolver", "wall",
                "load") if isinstance(r.get(k), float)}))
        out.write("# stop: %s\n" % v["stop"])
        out.write("# verdict: %s\n" % (v["note"] or "-"))
        out.write("# p %s fExt %s gciFine %s gciRatio %s pCoarse %s "
                  "asymptotic %s\n"
                  % (v["p"], v["fExt"], v["gciFine"], v.get("gciRatio"),
                     v.get("pCoarse"), "yes" if v["asymptotic"] else "no"))
    print("siloMeshStudy: wrote", f)


def read_csv(path):
    """meshStudy.csv: (rows as dicts of strings, the '#' lines)."""
    lines = open(path).read().splitlines()
    rows = list(csv.DictReader(x for x in lines if not x.startswith("#")))
    return rows, [x[2:] for x in lines if x.startswith("# ")]


def plot(rd, rows, v, where):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    main_rows = [x for x in rows if x["start"] != "rest (comparison)"]
    cmp_rows = [x for x in rows if x["start"] == "rest (comparison)"]
    fig, ax = plt.subplots(figsize=(5.5, 4))
    ax.plot([h(x) for x in main_rows], [1e3*x["Q"] for x in main_rows],
            "o-", label="simulation (steady Q; finer meshes from the mapped "
            "state)")
    if cmp_rows:
        ax.plot([h(x) for x in cmp_rows], [1e3*x["Q"] for x in cmp_rows],
                "x", ms=9, color="C2", label="from rest")
    hmax = max(h(x) for x in main_rows)
    if v["asymptotic"]:
        f1 = min(main_rows, key=h)
        c = (f1["Q"] - v["fExt"])/h(f1)**v["p"]
        hh = [hmax*k/50 for k in range(51)]
        ax.plot(hh, [1e3*(v["fExt"] + c*h**v["p"]) for h in hh], ":",
                color="C1", lw=1, label="Q0 + c dx^p")
        ax.errorbar([h(f1)], [1e3*f1["Q"]],
                    yerr=[1e3*v["gciFine"]*abs(f1["Q"])], fmt="none",
                    ecolor="C0", capsize=4, label="GCI of the finest mesh")
        ax.plot([0], [1e3*v["fExt"]], "s", mfc="none", color="C1",
                label="Richardson limit, p = %.2g" % v["p"])
    else:
        ax.text(0.03, 0.04, "not in the asymptotic range:\nno extrapolation",
                transform=ax.transAxes, fontsize=8, color="C3")
    qm = main_rows[0]["QModel"]
    if not math.isnan(qm):
        ax.axhline(1e3*qm, color="k", ls="--", lw=1,
                   label="analytical model (Eq. 23)")
    ax.set_xlim(left=-0.05*hmax, right=1.05*hmax)
    refineOnly = any("h" in x and x["h"] != x["dx"] for x in main_rows)
    plots.finish_q_plot(fig, ax, "orifice cell size (refine) [mm]"
                        if refineOnly else "dx [mm]", where,
                        os.path.join(rd, "meshStudy.png"))
