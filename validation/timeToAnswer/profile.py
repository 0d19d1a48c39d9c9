#!/usr/bin/python3
"""Where a tutorial's time step goes: the solver's profiling scopes
(granularDarcyFoam::alphaEqn, dilatation, pfEqn, granularViscosity, UEqn,
pEqn, diagnostics) and OpenFOAM's own (fvMatrix::solve.<field>).

    validation/timeToAnswer/profile.py [-tutorial DIR] [-endTime 0.05] [-dir RUNDIR]

Copies the tutorial (default tutorials/boxBottomSlot/3D), makes its case
(Allrun -prepare), switches profiling on in system/controlDict, runs the
solver to endTime without the steady stop and prints each scope's time per
step [ms], its own part (without the scopes inside it) and its share of the
time loop. The time is the profiler's wall clock: run it on an idle machine.
"""
import os, re, shutil, subprocess, sys

top = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def main(argv):
    o = dict(tutorial=os.path.join(top, "tutorials/boxBottomSlot/3D"), endTime="0.05",
             dir=os.path.join(top, "run/profile"))
    i = 0
    while i < len(argv):
        if argv[i][1:] in o and i + 1 < len(argv):
            o[argv[i][1:]] = argv[i + 1]
            i += 2
        else:
            sys.exit(__doc__)
    src = os.path.abspath(o["tutorial"])
    case = os.path.join(os.path.abspath(o["dir"]), os.path.relpath(src, top).replace("/", "_"))
    shutil.rmtree(case, ignore_errors=True)
    shutil.copytree(src, case)
    subprocess.run(["./Allclean"], cwd=case, capture_output=True)
    subprocess.run(["./Allrun", "-prepare", "-endTime", o["endTime"]], cwd=case,
                   capture_output=True, check=True)
    cd = os.path.join(case, "system/controlDict")
    s = open(cd).read()
    s = re.sub(r"^[ \t]*steadyStop\s*\{[^}]*\}[ \t]*\n", "", s, flags=re.M)
    s += "\nprofiling { active true; cpuInfo false; memInfo false; sysInfo false; }\n"
    open(cd, "w").write(s)
    with open(os.path.join(case, "log.granularDarcyFoam"), "w") as log:
        subprocess.run(["granularDarcyFoam"], cwd=case, stdout=log, stderr=subprocess.STDOUT,
                       check=True)
    text = open(os.path.join(case, "log.granularDarcyFoam")).read()
    steps = len(re.findall(r"^Time = ", text, flags=re.M))
    cpu = float(re.findall(r"ExecutionTime = ([0-9.]+) s", text)[-1])
    times = sorted((d for d in os.listdir(case) if re.match(r"^[0-9.e+-]+$", d)), key=float)
    prof = open(os.path.join(case, times[-1], "uniform", "profiling")).read()
    ents = re.findall(r'id\s+(\d+);\s*(?:parentId\s+(\d+);\s*)?description\s+"([^"]*)";'
                      r'\s*calls\s+(\d+);\s*totalTime\s+([0-9.e+-]+);\s*childTime\s+([0-9.e+-]+);',
                      prof)
    # v1912's lduMatrix::solver starts its profiling trigger in its
    # constructor and stops it in its destructor: a GAMG solver builds its
    # coarsest-level solver ("coarsestLevelCorr") when it is constructed, so
    # that scope spans the lifetime of the GAMG solve, not the work of the
    # coarsest level. It is not subtracted from its parent's own part.
    CLC = "lduMatrix::solver.coarsestLevelCorr"
    clc = {}
    for i, pid, d, c, t, ch in ents:
        if d == CLC:
            clc[pid] = clc.get(pid, 0) + float(t)
    loop = [float(t) for i, pid, d, c, t, ch in ents if d.startswith("time.run()")][0]
    print(f"{os.path.relpath(src, top)}: {steps} steps to {o['endTime']} s, solver CPU "
          f"{cpu:.2f} s ({1e3*cpu/steps:.1f} ms per step); profiled time loop {loop:.2f} s")
    print("| scope | calls | per step [ms] | own part per step [ms] | share of the time loop |")
    print("| --- | --- | --- | --- | --- |")
    for i, pid, d, c, t, ch in sorted(ents, key=lambda e: -float(e[4])):
        t, ch = float(t), float(ch) - clc.get(i, 0)
        if d.startswith(("application::", "time.run()", "functionObjects")) or t < 0.01*loop:
            continue
        if d == CLC:
            continue
        print(f"| {d} | {c} | {1e3*t/steps:.2f} | {1e3*(t - ch)/steps:.2f} | {100*t/loop:.0f} % |")
    if clc:
        print(f"\n({CLC} left out: in v1912 it times the lifetime of the coarsest-level "
              "solver object, which spans the whole GAMG solve, not the coarsest level's work)")

if __name__ == "__main__":
    main(sys.argv[1:])
