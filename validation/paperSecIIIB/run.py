#!/usr/bin/python3
"""Zhou et al. (2019) Sec. III B: 2D silo, L = 90 d, D = W = 0.25 L, with
granularDarcyFoam (Darcy, constant permeability zeta = 1, zetaInf 100).

usage: run.py [--res 32] [--cases none,0,0.25,...] [--endTime T] [--H 2.5]
              [--fill 2.4] [--write 0.02]
Each case is built in runs/r<res>_<name> from tests/silo2D/case and run
serially (one simulation at a time).  Case names: 'none' (gasModel none)
or a number Q_air* = Q_air/sqrt(g L^3) (Darcy)."""
import argparse, math, os, shutil, subprocess, sys, time

here = os.path.dirname(os.path.abspath(__file__))
root = os.path.abspath(os.path.join(here, "..", ".."))
template = os.path.join(root, "tests", "silo2D", "case")

g, d, rhoP, phib, etaF = 9.81, 0.5e-3, 2500.0, 0.6, 1.8e-5
rho = phib*rhoP                       # 1500, the paper's constant rho
L = 90*d                              # 45 mm
D = 0.25*L                            # 11.25 mm
W = 0.25*L                            # quasi-2D thickness for wall friction
thick = 1e-3                          # mesh slice thickness [m]
sgL3 = math.sqrt(g*L**3)              # [m2/s]
etaMax = 100*rho*sgL3
etaMin = rho*d*math.sqrt(g*d)
zeta = 1.0
kappaV = zeta*etaF/(rho*math.sqrt(g/L))


def sub(path, old, new):
    s = open(path).read()
    if old not in s:
        sys.exit("pattern %r not in %s" % (old, path))
    open(path, "w").write(s.replace(old, new))


def build(res, name, H, fill, endTime, write, pfGAMG=False):
    case = os.path.join(here, "runs", "r%d_%s" % (res, name))
    if os.path.isdir(case):
        shutil.rmtree(case)
    shutil.copytree(template, case)
    shutil.copytree(os.path.join(case, "0.orig"), os.path.join(case, "0"))
    dx = L/res
    nSide = int(round((L - D)/2/dx)); nOr = int(round(D/dx))
    assert nSide*2 + nOr == res, (nSide, nOr)
    nz = int(round(H*L/dx))
    x = [-L/2*1e3, -D/2*1e3, D/2*1e3, L/2*1e3]; z = nz*dx*1e3
    verts = []
    for y in (-0.5, 0.5):
        for zz in (0.0, z):
            for xx in x:
                verts.append((xx, y, zz))
    # order as in the template: y=-0.5 z=0 (0-3), y=-0.5 z=H (4-7),
    # y=0.5 z=0 (8-11), y=0.5 z=H (12-15)
    vs = "\n".join("    (%.6f %.6f %.6f)" % p for p in verts)
    bm = open(os.path.join(case, "system", "blockMeshDict")).read()
    i0 = bm.index("vertices"); i1 = bm.index("boundary")
    blocks = """vertices
(
%s
);
blocks
(
    hex (0 1 9 8 4 5 13 12) (%d 1 %d) simpleGrading (1 1 1)
    hex (1 2 10 9 5 6 14 13) (%d 1 %d) simpleGrading (1 1 1)
    hex (2 3 11 10 6 7 15 14) (%d 1 %d) simpleGrading (1 1 1)
);
""" % (vs, nSide, nz, nOr, nz, nSide, nz)
    open(os.path.join(case, "system", "blockMeshDict"), "w").write(
        bm[:i0] + blocks + bm[i1:])
    sub(os.path.join(case, "system", "setFieldsDict"), "(1 1 0.08)",
        "(1 1 %.6f)" % (fill*L))
    gp = os.path.join(case, "constant", "granularProperties")
    sub(gp, "etaMax 3759;     // 100 rho_b sqrt(g L^3), L = 40 mm",
        "etaMax %.6g;     // 100 rho sqrt(g L^3), L = 45 mm" % etaMax)
    sub(gp, "etaMin 1e-3;", "etaMin %.6g;      // rho d sqrt(g d)\n"
        "wallFriction { W %.6g; muW 0.1; }" % (etaMin, W))
    gas = os.path.join(case, "constant", "gasProperties")
    model = "none" if name == "none" else "Darcy"
    sub(gas, "gasModel none;", "gasModel %s;" % model)
    sub(gas, "permeabilityModel Ergun;",
        "permeabilityModel constant;\nconstantCoeffs { kappaV %.6g; }"
        "   // zeta = kappaV rho sqrt(g/L)/etaF = 1" % kappaV)
    Qair = 0.0 if name == "none" else float(name)*sgL3*thick
    sub(os.path.join(case, "0", "pf"), "Qair constant 0;",
        "Qair constant %.8g;" % Qair)
    cd = os.path.join(case, "system", "controlDict")
    sub(cd, "endTime 0.2;", "endTime %g;" % endTime)
    sub(cd, "writeInterval 0.1;", "writeInterval %g;" % write)
    fs = os.path.join(case, "system", "fvSolution")
    sub(fs, "transposeStabilisation 1;",
        "transposeStabilisation 1; pressureCoupling projection;")
    if pfGAMG:   # same tolerance, fewer iterations on fine meshes
        sub(fs, "pf { solver PCG; preconditioner DIC; tolerance 1e-10; relTol 0; }",
            "pf { solver GAMG; smoother DIC; tolerance 1e-10; relTol 0; }")
    return case, Qair


def run(case):
    env = os.environ
    for app in (["blockMesh"], ["setFields"], ["granularDarcyFoam"],
                ["postProcess", "-func", "writeCellCentres", "-time", "0"]):
        with open(os.path.join(case, "log." + app[0]), "w") as f:
            t0 = time.time()
            r = subprocess.call(app, cwd=case, stdout=f, stderr=subprocess.STDOUT)
        if r:
            print("  %s failed (rc %d), see %s" % (app[0], r, case)); return False
        if app[0] == "granularDarcyFoam":
            print("  solver wall time %.1f s" % (time.time() - t0))
    return True


if __name__ == "__main__":
    ap = argparse.ArgumentParser()
    ap.add_argument("--res", type=int, default=32)
    ap.add_argument("--cases", default="none,0,0.25,0.5,0.75,1.0")
    ap.add_argument("--endTime", type=float, default=0.5)
    ap.add_argument("--H", type=float, default=2.5)
    ap.add_argument("--fill", type=float, default=2.4)
    ap.add_argument("--write", type=float, default=0.02)
    ap.add_argument("--pfGAMG", action="store_true",
                    help="GAMG instead of PCG for pf (same tolerance 1e-10)")
    a = ap.parse_args()
    if not os.environ.get("WM_PROJECT_DIR"):
        sys.exit("source etc/bashrc (of this repository) first")
    print("L %.4g m D %.4g m sqrt(gL^3) %.5g m2/s etaMax %.5g etaMin %.4g "
          "kappaV %.5g m2" % (L, D, sgL3, etaMax, etaMin, kappaV))
    for name in a.cases.split(","):
        case, Qair = build(a.res, name, a.H, a.fill, a.endTime, a.write, a.pfGAMG)
        print("case %s: Qair %.5g m3/s (1 mm slice)" % (case, Qair)); sys.stdout.flush()
        run(case)
        sf = os.path.join(case, "postProcessing", "orificeMassFlow", "0",
                          "steadyFlow.dat")
        if os.path.exists(sf):
            print(open(sf).read())
        sys.stdout.flush()
