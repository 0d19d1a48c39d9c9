"""Shared helpers of the validation scripts that run copies of the
tutorials (row1Axi, row13D): run a tutorial's Allrun in a copy with siloCase
options that change the silo (e.g. -Qair 1e-4 -gasModel Darcy -d 4e-4: the
tutorial's whole case comes from siloCase, so no file is edited), read back
what the solver, orificeMassFlow and checkMesh reported, and merge the rows
into a results CSV."""
import csv, os, re, shutil, subprocess, sys, time
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)),
                                "..", "..", "python"))
from gdf import records  # noqa: E402


def run_tutorial(src, case, silo_args, allrun_args, info, edits=()):
    """Copy tutorial src to case, run ./Allrun with allrun_args and the
    siloCase options silo_args under /usr/bin/time (with edits, a list of
    (file, entry, value): make the case with Allrun -prepare, set those
    entries with foamDictionary (value None removes the entry), then run the
    solver), return info plus the
    results: rc, wall, orificeMassFlow's steady Q and model Q, steps, solver
    CPU, Re_p and inertial share at the orifice, cells, max
    non-orthogonality and peak memory."""
    shutil.rmtree(case, ignore_errors=True)
    shutil.copytree(src, case)
    subprocess.run(["./Allclean"], cwd=case, stdout=subprocess.DEVNULL,
                   stderr=subprocess.DEVNULL)
    allrun_args = list(allrun_args) + [str(a) for a in silo_args]
    t0 = time.time()
    if edits:
        # make the case (Allrun -prepare), set the entries (file, entry,
        # value) with foamDictionary, then run the solver as Allrun would
        subprocess.run(["./Allrun", "-prepare"] + allrun_args, cwd=case, check=True,
                       stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        for f, entry, value in edits:
            op = ["-remove"] if value is None else ["-set", value]
            subprocess.run(["foamDictionary", "-entry", entry] + op + [f],
                           cwd=case, check=True, stdout=subprocess.DEVNULL)
        with open(os.path.join(case, "log.granularDarcyFoam"), "w") as log:
            r = subprocess.run(["/usr/bin/time", "-f", "maxRSS %M", "granularDarcyFoam"],
                               cwd=case, stdout=log, stderr=subprocess.PIPE, text=True,
                               env=dict(os.environ, PWD=os.path.abspath(case)))
            log.write(r.stderr)                  # a crash's stack trace
    else:
        r = subprocess.run(["/usr/bin/time", "-f", "maxRSS %M", "./Allrun"] + allrun_args,
                           cwd=case, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE,
                           text=True)
    res = dict(info, rc=r.returncode, wall=round(time.time() - t0, 1))
    kv = records.read_steady(case, numbers=False)
    if kv is not None:
        for k in ("found", "Q", "QHalvesDiff", "QModel", "Q0Model", "QModelDiff"):
            res[k] = kv.get(k, "")
    log = os.path.join(case, "log.granularDarcyFoam")
    if os.path.exists(log):
        txt = open(log).read()
        res["steps"] = len(re.findall(r"^Time = ", txt, flags=re.M))
        m = re.findall(r"ExecutionTime = ([0-9.]+) s", txt)
        res["cpu"] = m[-1] if m else ""
        m = re.findall(r"Re_p ([0-9.e+-]+), inertial/viscous drag ([0-9.e+-]+)", txt)
        if m:
            res["Rep"], res["inertialShare"] = m[-1]
    cm = os.path.join(case, "log.siloMesh.checkMesh")
    if os.path.exists(cm):
        t = open(cm).read()
        m = re.search(r"cells:\s+(\d+)", t); res["cells"] = m.group(1) if m else ""
        m = re.search(r"non-orthogonality Max: ([0-9.]+)", t); res["nonOrthMax"] = m.group(1) if m else ""
    m = re.findall(r"maxRSS (\d+)", r.stderr)
    res["maxRSS_MB"] = round(int(m[-1])/1024, 1) if m else ""
    print(res, flush=True)
    return res


def tutorial_allrun_options(d):
    """dx, refine and the siloCase options of the tutorial's Allrun in
    folder d: ["-dx", dx, "-refine", refine, <the silo's options>]
    (refine empty: it follows dx)."""
    txt = open(os.path.join(d, "Allrun")).read()
    m = re.search(r"^dx=(\S*) refine=(\S*)", txt, flags=re.M)
    dx, refine = m.group(1), m.group(2) or m.group(1)
    m = re.search(r'^siloTutorial "\$@" -- (.*?) \|\| exit 1', txt, flags=re.M)
    return ["-dx", dx, "-refine", refine] + m.group(1).split()


def merge_csv(out, results, keys):
    """Write results into the CSV out, replacing rows of the same name and
    keeping the others.  Under a lock on out.lock and through a renamed
    temporary file, so that two studies writing the same CSV at once (two
    processes) neither lose each other's rows nor read a half-written file."""
    import fcntl
    with open(out + ".lock", "w") as lock:
        fcntl.flock(lock, fcntl.LOCK_EX)
        old = [r for r in csv.DictReader(open(out))] \
            if os.path.exists(out) else []
        names = {r["name"] for r in results}
        rows = [r for r in old if r["name"] not in names] + results
        tmp = out + ".tmp"
        with open(tmp, "w", newline="") as f:
            w = csv.DictWriter(f, fieldnames=keys, extrasaction="ignore")
            w.writeheader()
            for r in rows:
                w.writerow(r)
        os.replace(tmp, out)
    print("wrote", out)
