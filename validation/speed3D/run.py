#!/usr/bin/python3
"""Cost of a time step of the 3D row 1 silo at 14k-105k cells, from its
steady state: tutorials/cylinderBottomDisk/3D's siloCase options (dilatant
PailhaPouliquen, Macdonald's Ergun constants A 180 / B 1.8, Forchheimer,
Q_air 12 L/min) on four meshes, each made as the tutorial's (dx = 2 refine).

    run.py steady [LEVEL ...]        # the reference run of each mesh: from
                                     # rest to its steadyStop, the template
    run.py instr [-settings S] [-solver APP] [-steps N] [-tag T] LEVEL ...
                                     # callgrind: instructions per step from
                                     # the steady state, and per function
    run.py window [-settings S] [-solver APP] [-time T] [-tag T] LEVEL ...
                                     # Q over T seconds (default 0.02) from
                                     # the steady state, adjustable step
    run.py whole [-settings S] [-solver APP] [-tag T] LEVEL ...
                                     # from rest to steadyStop with S
    run.py prepare-pair [-settings S] [-steps N] LEVEL
                                     # a serial and a 2-rank case from the
                                     # steady state (run/speed3D/pair-LEVEL-S-*),
                                     # prints the two commands
    run.py pairs [-settings S] [-n N] [-tag T] LEVEL
                                     # the two in turn, N pairs: wall time of
                                     # the whole process, the ratio pair by pair
    run.py tutorial [-settings S] [-solver APP] [-tag T] TUTORIAL ...
                                     # a tutorial (e.g. cylinderBottomDisk/axi)
                                     # with S, from rest to its steadyStop
    run.py -list                     # the settings

LEVEL: c14k c32k c63k c105k (dx/refine 3.4/1.7, 2.6/1.3, 2/1, 1.7/0.85 mm).
Cases go to run/speed3D/ (git-ignored); rows to validation/speed3D/results.csv
(merged by name).  post.py writes tables.md and cost.png.
"""
import os, re, shutil, subprocess, sys, time

here = os.path.dirname(os.path.abspath(__file__))
top = os.path.dirname(os.path.dirname(here))
sys.path.insert(0, os.path.join(here, "..", "lib"))
from tutorialRuns import merge_csv, tutorial_allrun_options  # noqa: E402
RUN = os.path.join(top, "run", "speed3D")
TUT = os.path.join(top, "tutorials", "cylinderBottomDisk", "3D")
LEVELS = {"c14k": (3.4, 1.7), "c32k": (2.6, 1.3), "c63k": (2, 1), "c105k": (1.7, 0.85)}
CALLGRIND = ["valgrind", "--tool=callgrind", "--callgrind-out-file=callgrind.out"]
MPIRUN = ["mpirun", "-np", "2", "--allow-run-as-root", "--oversubscribe",
          "--mca", "mpi_yield_when_idle", "1"]


def tutorial_options():
    """The siloCase options of the tutorial's Allrun (the silo part)."""
    return tutorial_allrun_options(TUT)[4:]


# Settings: regex edits (file, pattern, replacement) of a case made with the
# template (etc/siloCase).  "template" is the template as it is.
def _fv(pattern, line):
    return ("system/fvSolution", pattern, line)


U_LINE = r'^\s*"U\.\*" \{.*\}.*$'
CACHE_ALL = "cache { grad(U); grad(p_rgh); grad(pf); grad(rho); grad(alpha.grains); }"
CACHE3 = "cache { grad(U); grad(p_rgh); grad(rho); }"
CACHE4 = "cache { grad(U); grad(p_rgh); grad(rho); grad(pf); }"
# the grad function object of grad(pf) replaced by a writeObjects of the
# cached one (the same field, computed by the solver's own uses)
GRADPF_WRITE = ("gradPf\n{\n    type            writeObjects;\n"
                "    libs            (\"libutilityFunctionObjects.so\");\n"
                "    objects         (grad(pf));\n    writeOption     anyWrite;\n"
                "    writeControl    writeTime;\n}")
SETTINGS = {
    "template": [],
    # fvSolution's cache: a gradient is computed once per change of its
    # field (OpenFOAM's solution::cache, gradScheme::grad), not at every use
    "gradCacheAll": [_fv(r"^PIMPLE$", CACHE_ALL + "\nPIMPLE")],
    "gradCache3": [_fv(r"^PIMPLE$", CACHE3 + "\nPIMPLE")],
    "gradCache4": [_fv(r"^PIMPLE$", CACHE4 + "\nPIMPLE"),
                   ("system/poreGasDiagnostics", r"(?s)^gradPf\n\{.*?\n\}", GRADPF_WRITE)],
}
P_FINAL = r"^\s*p_rghFinal \{.*\}.*$"
P_LINE = r"^\s*p_rgh \{.*\}.*$"
U_LINE = r'^\s*"U\.\*" \{.*\}.*$'
SETTINGS.update({
    # the last (only) p_rgh solve of a step: tolerance, or a relTol
    "pTol7": [_fv(P_FINAL, "    p_rghFinal { $p_rgh; relTol 0; tolerance 1e-7; }")],
    "pTol6": [_fv(P_FINAL, "    p_rghFinal { $p_rgh; relTol 0; tolerance 1e-6; }")],
    "pRel3": [_fv(P_FINAL, "    p_rghFinal { $p_rgh; relTol 1e-3; }")],
    "pRel2": [_fv(P_FINAL, "    p_rghFinal { $p_rgh; relTol 1e-2; }")],
    # p_rgh's multigrid (p_rghFinal takes it over with $p_rgh)
    **{k: [_fv(P_LINE, "    p_rgh { solver GAMG; " + v + " tolerance 1e-8; relTol 0.01; "
                "nCellsInCoarsestLevel $gamgCoarsestCells; }")]
       for k, v in (("pGS", "smoother GaussSeidel;"), ("pDICGS", "smoother DICGaussSeidel;"),
                    ("pSGS", "smoother symGaussSeidel;"), ("pPost1", "smoother DIC; nPostSweeps 1;"),
                    ("pFin1", "smoother DIC; nFinestSweeps 1;"),
                    ("pPre1", "smoother DIC; nPreSweeps 1; nPostSweeps 1;"))},
    # U: a looser relTol
    "URel3": [_fv(U_LINE, '    "U.*" { solver PBiCGStab; preconditioner DILU; tolerance 1e-8; relTol 3e-3; }')],
    "URel2": [_fv(U_LINE, '    "U.*" { solver PBiCGStab; preconditioner DILU; tolerance 1e-8; relTol 1e-2; }')],
    "URel3e2": [_fv(U_LINE, '    "U.*" { solver PBiCGStab; preconditioner DILU; tolerance 1e-8; relTol 3e-2; }')],
    "URel1": [_fv(U_LINE, '    "U.*" { solver PBiCGStab; preconditioner DILU; tolerance 1e-8; relTol 0.1; }')],
    "UTol5": [_fv(U_LINE, '    "U.*" { solver PBiCGStab; preconditioner DILU; tolerance 1e-5; relTol 1e-3; }')],
    "UTol6": [_fv(U_LINE, '    "U.*" { solver PBiCGStab; preconditioner DILU; tolerance 1e-6; relTol 1e-3; }')],
})


def apply_settings(case, name):
    """The edits of each of the settings joined by '+' (e.g. URel2+pTol7)."""
    for fn, pat, rep in [e for n in name.split("+") for e in SETTINGS[n]]:
        p = os.path.join(case, *fn.split("/"))
        if fn == "system/poreGasDiagnostics" and not os.path.exists(p):
            continue            # gasModel none: siloCase leaves it out
        t = open(p).read()
        t, n = re.subn(pat, rep, t, flags=re.M)
        if n != 1:
            sys.exit(f"settings {name}: {pat!r} matched {n} times in {p}")
        open(p, "w").write(t)


def sh(cmd, cwd, log):
    with open(os.path.join(cwd, log), "w") as f:
        return subprocess.run(cmd, cwd=cwd, stdout=f, stderr=subprocess.STDOUT).returncode


def edit(path, subs):
    t = open(path).read()
    for pat, rep in subs:
        t, n = re.subn(pat, rep, t, flags=re.M)
        if n != 1:
            sys.exit(f"{pat!r} matched {n} times in {path}")
    open(path, "w").write(t)


def mesh_case(level):
    """run/speed3D/mesh-LEVEL: the tutorial's case at this mesh (siloCase)."""
    dx, refine = LEVELS[level]
    mesh = os.path.join(RUN, "mesh-" + level)
    if not os.path.exists(os.path.join(mesh, "system", "siloParameters")):
        shutil.rmtree(mesh, ignore_errors=True)
        os.makedirs(RUN, exist_ok=True)
        rc = subprocess.run(["siloCase", "-case", mesh] + tutorial_options() +
                            ["-dx", str(dx), "-refine", str(refine)],
                            stdout=subprocess.DEVNULL).returncode
        if rc:
            sys.exit(f"siloCase failed for {level}")
    return mesh


def cells(case):
    m = re.search(r"cells:\s+(\d+)", open(os.path.join(case, "log.siloMesh.checkMesh")).read())
    return int(m.group(1))


def times(case):
    out = []
    for d in os.listdir(case):
        try:
            out.append((float(d), d))
        except ValueError:
            pass
    return sorted(out)


def steady_dir(level):
    return os.path.join(RUN, "steady-" + level)


def steady_start(level):
    """(time name, last deltaT) of the steady state of the reference run."""
    case = steady_dir(level)
    t = times(case)[-1][1]
    txt = open(os.path.join(case, "log.granularDarcyFoam")).read()
    dts = re.findall(r"^deltaT = (\S+)", txt, flags=re.M)
    return t, float(dts[-1])


def steady_flow(case):
    """Q [g/s] and the stop time of orificeMassFlow's steadyFlow.dat."""
    for d in ("0",) + tuple(x[1] for x in times(case)):
        sf = os.path.join(case, "postProcessing", "orificeMassFlow", d, "steadyFlow.dat")
        if os.path.exists(sf):
            kv = dict(l.split()[:2] for l in open(sf) if l.strip() and not l.startswith("#"))
            return kv
    return {}


def solve_stats(txt, steps):
    def its(field):
        return [int(x) for x in re.findall(r"Solving for %s, .*No Iterations (\d+)" % field, txt)]
    return dict(
        itU=round(sum(sum(its(c)) for c in ("Ux", "Uy", "Uz"))/steps, 2),
        itp_rgh=round(sum(its("p_rgh"))/steps, 2),
        itpf=round(sum(its("pf"))/steps, 2),
        pfSolves=round(len(its("pf"))/steps, 2))


def log_stats(case, log="log.granularDarcyFoam"):
    txt = open(os.path.join(case, log)).read()
    steps = len(re.findall(r"^Time = ", txt, flags=re.M))
    ex = [float(x) for x in re.findall(r"^ExecutionTime = ([0-9.]+) s", txt, flags=re.M)]
    row = dict(steps=steps, cpu=ex[-1] if ex else "")
    if steps:
        row.update(solve_stats(txt, steps))
    return row


KEYS = ["name", "kind", "level", "settings", "solver", "cells", "steps", "t0", "t1",
        "deltaT", "cpu", "wall", "load", "clockPerStep", "Q", "itU", "itp_rgh", "itpf", "pfSolves",
        "instrPerStep", "instrPerCellStep", "parts"]


def merge(rows):
    """The rows into results.csv, replacing those of the same name."""
    merge_csv(os.path.join(here, "results.csv"), rows, KEYS)


def load():
    return f"{os.getloadavg()[0]:.1f}"


# ---------------------------------------------------------------------------
def run_steady(level, settings="template", solver="granularDarcyFoam", name=None):
    """From rest to steadyStop (the template's), the reference run."""
    mesh = mesh_case(level)
    case = os.path.join(RUN, name) if name else steady_dir(level)
    shutil.rmtree(case, ignore_errors=True)
    shutil.copytree(mesh, case)
    return solve_from_rest(case, settings, solver, dict(
        name=name or f"steady-{level}", kind="whole" if name else "steady",
        level=level))


def solve_from_rest(case, settings, solver, row):
    """Apply the settings, run the solver from rest to its steadyStop and
    record the row (with the cells, wall time, load, the log's figures
    and the steady Q [g/s]) in results.csv."""
    apply_settings(case, settings)
    l0, t0 = load(), time.time()
    rc = sh(["nice", "-n", "10", solver], case, "log.granularDarcyFoam")
    row = dict(row, settings=settings, solver=solver, cells=cells(case),
               wall=round(time.time() - t0, 1), load=f"{l0}-{load()}", t0=0)
    if rc:
        sys.exit(f"{case}: solver exit {rc}")
    row.update(log_stats(case))
    kv = steady_flow(case)
    row["Q"] = round(1e3*float(kv["Q"]), 5) if "Q" in kv else ""
    row["t1"] = times(case)[-1][1]
    print(row, flush=True)
    merge([row])
    return row


def from_steady(level, case, settings, end=None, steps=None, adjustable=False):
    """A copy of the steady run's mesh, dictionaries and last state."""
    src = steady_dir(level)
    t0, dt = steady_start(level)
    shutil.rmtree(case, ignore_errors=True)
    os.makedirs(case)
    for d in ("constant", "system", t0):
        shutil.copytree(os.path.join(src, d), os.path.join(case, d))
    shutil.copy(os.path.join(src, "log.siloMesh.checkMesh"), case)
    # orificeMassFlow continues its record from the state it wrote
    apply_settings(case, settings)
    dt = float(f"{dt:.3g}")
    if steps is not None:
        end = float(t0) + steps*dt
    subs = [(r"^endTime .*;", f"endTime         {end:.8g};"),
            (r"^writeInterval .*;", "writeInterval   1;"),
            (r"^startFrom .*;", "startFrom       startTime;"),
            (r"^startTime .*;", f"startTime       {t0};"),
            (r"^deltaT .*;", f"deltaT          {dt:g};"),
            (r"^\s*steadyStop .*\n", "")]
    if not adjustable:
        subs.append((r"^adjustTimeStep .*;", "adjustTimeStep  no;"))
    edit(os.path.join(case, "system", "controlDict"), subs)
    # the steady run's own endTime is not in controlDict but in siloParameters
    return t0, dt, end


def callgrind_tree(case):
    """(inclusive count of each function, count of each caller -> callee
    call) from callgrind_annotate's calling tree of case/callgrind.out."""
    out = subprocess.run(["callgrind_annotate", "--inclusive=yes", "--tree=calling",
                          "--threshold=100", "callgrind.out"], cwd=case,
                         capture_output=True, text=True).stdout
    incl, calls, fn = {}, {}, None
    line_re = re.compile(r"^\s*([\d,]+)\s+(?:\(\s*[\d.]+%\)\s+)?([*>])\s+(.*?)"
                         r"(?:\s+\(\d+x\))?(?:\s+\[[^]]*\])?\s*$")
    for line in out.splitlines():
        m = line_re.match(line)
        if not m:
            continue
        n, kind, name = int(m.group(1).replace(",", "")), m.group(2), m.group(3)
        name = re.sub(r"^[^:]*:", "", name, count=1)     # file: prefix
        if kind == "*":
            fn = name
            incl[fn] = incl.get(fn, 0) + n
        elif fn is not None:
            calls[(fn, name)] = calls.get((fn, name), 0) + n
    return incl, calls


# The parts of a step: (name, [(caller pattern or None, function pattern)]):
# the inclusive count of the functions (None) or of the calls from the
# caller, summed.  "rest" is the total less the parts above it.
MAIN = r"^main$"
GSOLVE = r"^Foam::fvMesh::solve\(Foam::fvMatrix<double>&"
PARTS = [
    ("total", [(None, MAIN)]),
    ("U solve", [(None, r"^Foam::fvMatrix<Foam::Vector<double> >::solveSegregated\(")]),
    ("p_rgh solve", [(MAIN, GSOLVE)]),
    ("pf (Picard: K, assembly, solves)", [(None, r"^Foam::poreGasModels::\w+::correct\(")]),
    ("MULES (alpha, grainFraction)", [(None, r"^Foam::granularPhaseModels::\w+::solveAlpha\(")]),
    ("dilatation", [(MAIN, r"^Foam::granularPhaseModels::\w+::correct\(")]),
    ("density", [(None, r"^Foam::granularPhaseModels::\w+::correctDensity\(")]),
    ("viscosity", [(MAIN, r"^Foam::granularViscosityModel::shearRate\("),
                   (MAIN, r"^Foam::granularPhaseModels?::(\w+::)?eta\("),
                   (MAIN, r"^Foam::granularViscosityModels::\w+::I\("),
                   (MAIN, r"^Foam::granularViscosityModel::illPosed\(")]),
    ("reconstruct", [(MAIN, r"^main::\{lambda")]),
    ("function objects", [(None, r"^Foam::functionObjectList::execute\(\)")]),
    ("rest (assembly, Courant, field algebra)", []),
    # of which, across the parts above
    ("(pf solve)", [("poreGasModels::", GSOLVE)]),
    ("(gradients, Gauss)", [(None, r"^Foam::fv::gaussGrad<[^>]*(<double>)?\s*>::calcGrad\(")]),
]


def parts(case):
    """Count of each part over the run of case (callgrind)."""
    incl, calls = callgrind_tree(case)
    res = {}
    for key, specs in PARTS:
        n = 0
        for caller, pat in specs:
            if caller is None:
                n += sum(v for f, v in incl.items() if re.search(pat, f))
            else:
                n += sum(v for (c, f), v in calls.items()
                         if re.search(caller, c) and re.search(pat, f))
        res[key] = n
    top = [k for k, _ in PARTS]
    i = top.index("rest (assembly, Courant, field algebra)")
    res[top[i]] = res["total"] - sum(res[k] for k in top[1:i])
    return res


def run_instr(level, settings, solver, steps, tag=""):
    """Instructions per step from the steady state: a run of `steps` steps
    less one of steps/4, both under callgrind."""
    name = f"instr-{level}-{settings}" + (f"-{solver}" if solver != "granularDarcyFoam" else "") + tag
    counts, pp = {}, {}
    for n in (steps//4, steps):
        case = os.path.join(RUN, name + ("" if n == steps else "-short"))
        t0, dt, end = from_steady(level, case, settings, steps=n)
        rc = sh(["nice", "-n", "10"] + CALLGRIND + [solver], case, "log.granularDarcyFoam")
        if rc:
            sys.exit(f"{case}: solver exit {rc}")
        for line in open(os.path.join(case, "callgrind.out")):
            if line.startswith("summary:") or line.startswith("totals:"):
                counts[n] = int(line.split()[1])
        pp[n] = parts(case)
    d = steps - steps//4
    per = (counts[steps] - counts[steps//4])//d
    row = dict(name=name, kind="instr", level=level, settings=settings, solver=solver,
               cells=cells(case), t0=t0, t1=f"{end:.8g}", deltaT=dt, load=load(),
               instrPerStep=per, instrPerCellStep=round(per/cells(case)))
    st = log_stats(case)
    short = log_stats(os.path.join(RUN, name + "-short"))
    row["steps"] = d
    for k in ("itU", "itp_rgh", "itpf", "pfSolves"):
        row[k] = round((st[k]*st["steps"] - short[k]*short["steps"])/d, 2)
    row["parts"] = ";".join(f"{k}={(pp[steps][k] - pp[steps//4][k])//d}"
                            for k, _ in PARTS)
    print(row, flush=True)
    merge([row])


def window_flow(case, t0):
    """Mean Q [g/s] after t0: sum of Qi deltaT over the steps of
    orificeMassFlow's record, over the time they span."""
    base = os.path.join(case, "postProcessing", "orificeMassFlow")
    rows = []
    for d in os.listdir(base):
        f = os.path.join(base, d, "orificeMassFlow.dat")
        if os.path.exists(f):
            rows += [tuple(map(float, l.split()[:2])) for l in open(f)
                     if l.strip() and not l.startswith("#")]
    rows = sorted(r for r in rows if r[0] > t0 + 1e-12)
    mass, tp = 0.0, t0
    for t, qi in rows:
        mass += qi*(t - tp)
        tp = t
    return round(1e3*mass/(tp - t0), 5), len(rows)


def run_window(level, settings, solver, T, tag=""):
    """Q over T seconds from the steady state, the Courant-limited step."""
    name = f"window-{level}-{settings}" + (f"-{solver}" if solver != "granularDarcyFoam" else "") + tag
    case = os.path.join(RUN, name)
    end = float(steady_start(level)[0]) + T
    t0, dt, _ = from_steady(level, case, settings, end=end, adjustable=True)
    l0, w0 = load(), time.time()
    rc = sh(["nice", "-n", "10", solver], case, "log.granularDarcyFoam")
    if rc:
        sys.exit(f"{case}: solver exit {rc}")
    row = dict(name=name, kind="window", level=level, settings=settings, solver=solver,
               cells=cells(case), t0=t0, t1=f"{end:.8g}", wall=round(time.time() - w0, 1),
               load=f"{l0}-{load()}")
    row.update(log_stats(case))
    row["Q"], n = window_flow(case, float(t0))
    if n != row["steps"]:
        sys.exit(f"{case}: {n} rows in the record for {row['steps']} steps")
    print(row, flush=True)
    merge([row])


def tutorial_case(tut):
    """dx, refine and the siloCase options of a tutorial's Allrun."""
    return tutorial_allrun_options(os.path.join(top, "tutorials",
                                                *tut.split("/")))


def run_tutorial(tut, settings, solver, tag=""):
    """A tutorial's case (siloCase, its Allrun's options) with the settings,
    from rest to its steadyStop."""
    name = f"tut-{tut.replace('/', '_')}-{settings}" + \
        (f"-{solver}" if solver != "granularDarcyFoam" else "") + tag
    case = os.path.join(RUN, name)
    shutil.rmtree(case, ignore_errors=True)
    os.makedirs(RUN, exist_ok=True)
    rc = subprocess.run(["siloCase", "-case", case] + tutorial_case(tut),
                        stdout=subprocess.DEVNULL).returncode
    if rc:
        sys.exit(f"siloCase failed for {tut}")
    solve_from_rest(case, settings, solver,
                    dict(name=name, kind="tutorial", level=tut))


def pair_cases(level, settings):
    base = os.path.join(RUN, f"pair-{level}-{settings}")
    return base + "-serial", base + "-np2"


def prepare_pair(level, settings, steps):
    """A serial case and its 2-rank decomposition (the template's simple
    decomposition in z), both from the steady state, `steps` fixed steps,
    starting from the steady time at every run (startFrom startTime): the
    runs can be repeated."""
    serial, par = pair_cases(level, settings)
    from_steady(level, serial, settings, steps=steps)
    shutil.rmtree(par, ignore_errors=True)
    shutil.copytree(serial, par)
    dd = os.path.join(par, "system", "decomposeParDict")
    edit(dd, [(r"^numberOfSubdomains\s+\d+;", "numberOfSubdomains 2;")])
    if sh(["decomposePar", "-force"], par, "log.decomposePar"):
        sys.exit(f"{par}: decomposePar failed")
    print("serial:  ", " ".join(pair_commands(level, settings)[0]))
    print("2 ranks: ", " ".join(pair_commands(level, settings)[1]))


def pair_commands(level, settings, solver="granularDarcyFoam"):
    serial, par = pair_cases(level, settings)
    return ([solver, "-case", serial],
            MPIRUN + [solver, "-parallel", "-case", par])


def step_clock(log):
    """Solver clock per step (ClockTime, first step excluded)."""
    ck = [float(x) for x in re.findall(r"ClockTime = ([0-9.]+) s", open(log).read())]
    return (ck[-1] - ck[0])/(len(ck) - 1) if len(ck) > 1 else float("nan")


def run_pairs(level, settings, n, tag=""):
    """The serial and the 2-rank run in turn (serial first), n pairs: the
    whole process's wall time of each, the ratio pair by pair, its median."""
    import resource, statistics
    cmds = pair_commands(level, settings)
    serial, par = pair_cases(level, settings)
    rows, ratios = [], []
    for i in range(n):
        w = []
        for cmd, case in zip(cmds, (serial, par)):
            l0 = load()
            r0 = resource.getrusage(resource.RUSAGE_CHILDREN)
            t0 = time.monotonic()
            with open(os.path.join(case, "log.pair"), "w") as f:
                rc = subprocess.run(cmd, stdout=f, stderr=subprocess.STDOUT).returncode
            wall = time.monotonic() - t0
            r1 = resource.getrusage(resource.RUSAGE_CHILDREN)
            if rc:
                sys.exit(f"{case}: exit {rc}")
            cpu = (r1.ru_utime - r0.ru_utime) + (r1.ru_stime - r0.ru_stime)
            w.append(wall)
            rows.append(dict(name=f"pair-{level}-{settings}{tag}-{i}-{len(w)}", kind="pair",
                             level=level, settings=settings, solver="2 ranks" if len(w) == 2 else "serial",
                             cells=cells(serial), steps=log_stats(case, "log.pair")["steps"],
                             wall=round(wall, 2), cpu=round(cpu, 2), load=f"{l0}-{load()}",
                             clockPerStep=round(step_clock(os.path.join(case, "log.pair")), 4)))
        ratios.append(w[0]/w[1])
        print(f"pair {i}: serial {w[0]:.2f} s, 2 ranks {w[1]:.2f} s, speed-up {ratios[-1]:.3f}",
              flush=True)
    print(f"median speed-up {statistics.median(ratios):.3f} (min {min(ratios):.3f}, "
          f"max {max(ratios):.3f}), load {load()}")
    merge(rows)


def main(argv):
    if argv[:1] == ["-list"]:
        for k, v in SETTINGS.items():
            print(k, v)
        return
    mode = argv.pop(0)
    opts = dict(settings="template", solver="granularDarcyFoam", steps=16, time=0.02,
                tag="", n=5)
    while argv and argv[0].startswith("-"):
        a = argv.pop(0)
        k = a[1:]
        if k not in opts:
            sys.exit(f"unknown option {a}")
        opts[k] = type(opts[k])(argv.pop(0))
    if any(s not in SETTINGS for s in opts["settings"].split("+")):
        sys.exit(f"unknown settings {opts['settings']} (run.py -list)")
    if mode == "tutorial":
        for tut in argv:
            run_tutorial(tut, opts["settings"], opts["solver"], opts["tag"])
        return
    for level in argv or list(LEVELS):
        if level not in LEVELS:
            sys.exit(f"unknown level {level}: valid {' '.join(LEVELS)}")
        if mode == "steady":
            run_steady(level)
        elif mode == "whole":
            run_steady(level, opts["settings"], opts["solver"],
                       name=f"whole-{level}-{opts['settings']}{opts['tag']}")
        elif mode == "instr":
            run_instr(level, opts["settings"], opts["solver"], opts["steps"], opts["tag"])
        elif mode == "prepare-pair":
            prepare_pair(level, opts["settings"], opts["steps"])
        elif mode == "pairs":
            run_pairs(level, opts["settings"], opts["n"], opts["tag"])
        elif mode == "window":
            run_window(level, opts["settings"], opts["solver"], opts["time"], opts["tag"])
        else:
            sys.exit(f"unknown mode {mode}")


if __name__ == "__main__":
    main(sys.argv[1:])
