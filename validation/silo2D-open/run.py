#!/usr/bin/python3
"""2D open-top silo validation of granularDarcyFoam (see README.md).

Usage: ./run.py [step ...]   steps: scaling fill balance parallel bench benchYield scalingFine post
(no argument = all, in that order; `post` only re-reads runs/ and writes
CSV + PNG).  Runs go to runs/ (git-ignored), ONE simulation at a time.
Needs the project environment, `. etc/bashrc` (done here if WM_PROJECT_DIR is unset).
"""
import os, sys, subprocess, shutil, time, re, math
here = os.path.dirname(os.path.abspath(__file__))
runs = os.path.join(here, 'runs')
ref = os.path.join(here, 'template')   # frozen copy of ../silo2D-stability/case (3ee5fc1)
RHO, G, T = 1500.0, 9.81, 1e-3   # bulk density, gravity, cell thickness [m]

HDR = 'FoamFile { version 2.0; format ascii; class dictionary; object %s; }\n'

def sh(cmd, cwd, log):
    t0 = time.time()
    with open(os.path.join(cwd, log), 'w') as f:
        r = subprocess.run(cmd, shell=True, cwd=cwd, stdout=f,
                           stderr=subprocess.STDOUT, executable='/bin/bash')
    if r.returncode:
        raise RuntimeError('%s failed in %s (see %s)' % (cmd, cwd, log))
    return time.time() - t0

def make_case(name, L, H, D, fill, dx, endTime, maxCo=0.2):
    """L, H, D, fill, dx in mm. Orifice centred in the floor."""
    c = os.path.join(runs, name)
    shutil.rmtree(c, ignore_errors=True)
    shutil.copytree(ref, c)
    shutil.copytree(os.path.join(c, '0.orig'), os.path.join(c, '0'))
    n1 = (L - D) / 2 / dx; n2 = D / dx; nz = H / dx
    for n in (n1, n2, nz):
        assert abs(n - round(n)) < 1e-9, (name, n)
    n1, n2, nz = int(round(n1)), int(round(n2)), int(round(nz))
    a, b = L / 2, D / 2
    pts = [(-a, -0.5, 0), (-b, -0.5, 0), (b, -0.5, 0), (a, -0.5, 0),
           (-a, -0.5, H), (-b, -0.5, H), (b, -0.5, H), (a, -0.5, H)]
    pts += [(x, 0.5, z) for (x, _, z) in pts]
    verts = '\n'.join('    (%g %g %g)' % p for p in pts)
    bm = HDR % 'blockMeshDict' + """scale 0.001;
vertices
(
%s
);
blocks
(
    hex (0 1 9 8 4 5 13 12) (%d 1 %d) simpleGrading (1 1 1)
    hex (1 2 10 9 5 6 14 13) (%d 1 %d) simpleGrading (1 1 1)
    hex (2 3 11 10 6 7 15 14) (%d 1 %d) simpleGrading (1 1 1)
);
boundary
(
    orifice { type patch; faces ((1 2 10 9)); }
    walls { type wall; faces ((0 1 9 8) (2 3 11 10) (0 8 12 4) (3 7 15 11)); }
    top { type patch; faces ((4 12 13 5) (5 13 14 6) (6 14 15 7)); }
    frontAndBack { type empty; faces ((0 4 5 1) (1 5 6 2) (2 6 7 3) (8 9 13 12) (9 10 14 13) (10 11 15 14)); }
);
""" % (verts, n1, nz, n2, nz, n1, nz)
    open(os.path.join(c, 'system/blockMeshDict'), 'w').write(bm)
    sf = HDR % 'setFieldsDict' + """defaultFieldValues ( volScalarFieldValue alpha.grains 0 );
regions ( boxToCell { box (-1 -1 -1) (1 1 %g); fieldValues ( volScalarFieldValue alpha.grains 1 ); } );
""" % (fill * 1e-3)
    open(os.path.join(c, 'system/setFieldsDict'), 'w').write(sf)
    etaMax = 100 * RHO * math.sqrt(G * (L * 1e-3) ** 3)
    gp = open(os.path.join(c, 'constant/granularProperties')).read()
    gp = re.sub(r'etaMax\s+[^;]*;[^\n]*', 'etaMax %.1f;  // 100 rho sqrt(g L^3), L = %g mm' % (etaMax, L), gp)
    open(os.path.join(c, 'constant/granularProperties'), 'w').write(gp)
    cd = HDR % 'controlDict' + """application granularDarcyFoam;
startFrom latestTime; startTime 0; stopAt endTime; endTime %g;
deltaT 1e-5; writeControl adjustableRunTime; writeInterval %g;
purgeWrite 0; writeFormat binary; writePrecision 8; timeFormat general; timePrecision 6;
runTimeModifiable false; adjustTimeStep yes; maxCo %g; maxAlphaCo %g; maxDeltaT 1e-3;
functions
{
    orificeMassFlow
    {
        type orificeMassFlow; libs ("libgranularFunctionObjects.so");
        patches (orifice);
        writeControl timeStep; writeInterval 1; writePrecision 10;
    }
}
""" % (endTime, endTime, maxCo, maxCo)
    open(os.path.join(c, 'system/controlDict'), 'w').write(cd)
    open(os.path.join(c, 'system/decomposeParDict'), 'w').write(
        HDR % 'decomposeParDict' + 'numberOfSubdomains 2;\nmethod simple;\n'
        'simpleCoeffs { n (2 1 1); delta 0.001; }\n')
    sh('blockMesh', c, 'log.blockMesh')
    sh('setFields', c, 'log.setFields')
    return c

def run(c, np=1, mpiopts=''):
    if np == 1:
        w = sh('granularDarcyFoam', c, 'log.granularDarcyFoam')
    else:
        sh('decomposePar -force', c, 'log.decomposePar')
        w = sh('mpirun -np %d --oversubscribe %s granularDarcyFoam -parallel' % (np, mpiopts),
               c, 'log.granularDarcyFoam')
    open(os.path.join(c, 'wall.txt'), 'w').write('%.2f\n' % w)
    b = subprocess.run('md5sum $(which granularDarcyFoam) $FOAM_USER_LIBBIN/*.so 2>/dev/null; '
                       'ls -l --time-style=full-iso $(which granularDarcyFoam); uptime',
                       shell=True, capture_output=True, text=True, executable='/bin/bash').stdout
    open(os.path.join(c, 'build.txt'), 'w').write(b)
    print('%s: %.1f s wall' % (os.path.basename(c), w), flush=True)
    return w

# ---- case definitions (mm) -------------------------------------------------
SCALING = [('scale_D%d' % D, dict(L=60, H=90, D=D, fill=80, dx=1, endTime=0.2))
           for D in (4, 6, 8, 10, 12, 14)]
SCALING_FINE = [('scaleFine_D%d' % D, dict(L=60, H=90, D=D, fill=80, dx=0.5, endTime=0.12))
                for D in (6, 14, 10)]     # grid check at 0.5 mm cells (shorter: 8x the cost)
FILL = [('fill_D10_h50', dict(L=60, H=90, D=10, fill=50, dx=1, endTime=0.2))]
BALANCE = [('balance', dict(L=40, H=60, D=10, fill=40, dx=1, endTime=1.0))]
PARALLEL = [('par_serial', dict(L=40, H=60, D=10, fill=40, dx=1, endTime=0.2)),
            ('par_np2', dict(L=40, H=60, D=10, fill=40, dx=1, endTime=0.2)),
            ('par_np2yield', dict(L=40, H=60, D=10, fill=40, dx=1, endTime=0.2))]
BENCH = [('bench_serial', dict(L=40, H=40, D=10, fill=35, dx=0.625, endTime=0.1)),
         ('bench_np2', dict(L=40, H=40, D=10, fill=35, dx=0.625, endTime=0.1))]
# same as bench_np2, but OpenMPI ranks yield the core while waiting (they
# busy-poll by default, which is very costly on an oversubscribed machine)
BENCH_YIELD = [('bench_np2yield', dict(L=40, H=40, D=10, fill=35, dx=0.625, endTime=0.1))]
STEPS = dict(benchYield=BENCH_YIELD, scaling=SCALING, scalingFine=SCALING_FINE, fill=FILL, balance=BALANCE, parallel=PARALLEL, bench=BENCH)

def do(step):
    for name, p in STEPS[step]:
        c = make_case(name, **p)
        if name.endswith('np2yield'):
            run(c, 2, '--mca mpi_yield_when_idle 1')
        else:
            run(c, 2 if name.endswith('np2') else 1)

if __name__ == '__main__':
    if not os.environ.get('WM_PROJECT_DIR'):
        sys.exit("source etc/bashrc (of this repository) first")
    steps = sys.argv[1:] or ['scaling', 'fill', 'balance', 'parallel', 'scalingFine', 'bench', 'benchYield', 'post']
    for s in steps:
        if s == 'post':
            subprocess.run(['/usr/bin/python3', os.path.join(here, 'post.py')], check=True)
        elif s in STEPS:
            do(s)
        elif s.startswith('test'):       # quick smoke test: ./run.py test
            run(make_case('test', L=60, H=90, D=6, fill=80, dx=1, endTime=0.002))
        else:
            sys.exit('unknown step ' + s)
