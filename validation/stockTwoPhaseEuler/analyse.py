#!/usr/bin/env python3
"""Reduce the runs to results.csv: wall s per simulated s, dt, Q (kg/s/m)."""
import glob, os, re, math, csv, sys
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)),
                                '..', '..', 'python'))
from gdf import records  # noqa: E402
here = os.path.dirname(os.path.abspath(__file__))
rhoP, thick, rhob, g, D, C = 2500.0, 1e-3, 1500.0, 9.81, 8e-3, 1.5
Qan = C*rhob*math.sqrt(g)*D**1.5   # = 5.04 kg/s/m (the brief quoted ~3.8, i.e. C ~ 1.13)
def num(path):
    rows = []
    for l in open(path):
        if l.startswith('#') or not l.strip(): continue
        rows.append([float(x) for x in l.split()])
    return rows
def dts(log):
    return [float(m.group(1)) for m in re.finditer(r'^deltaT = (\S+)', open(log).read(), re.M)]
def wall(run): return float(open(os.path.join(run, 'wall.txt')).read().split()[1])
def cpu(log):
    m = re.findall(r'ExecutionTime = (\S+) s', open(log).read()); return float(m[-1]) if m else float('nan')
def window_mean(t, q, t0, t1):
    """time-average of a step series q(t) over [t0,t1] (q held over the step ending at t)."""
    s = 0.0; tp = None
    for ti, qi in zip(t, q):
        if tp is not None and ti > t0 and tp < t1:
            s += qi*(min(ti, t1) - max(tp, t0))
        tp = ti
    return s/(t1 - t0)
out = []
for run in sorted(glob.glob(os.path.join(here, 'run-*'))):
    name = os.path.basename(run)[4:]
    if not os.path.exists(os.path.join(run, 'wall.txt')): continue
    if name == 'granularDarcyFoam':
        log = os.path.join(run, 'log.granularDarcyFoam')
        r = records.read_flow(run)                          # gdf.records
        t = [x[0] for x in r]; q = [x[1] for x in r]       # already kg/s per metre
        Minv = [x[3] for x in r]                            # remaining kg/m
        tinv = t
    else:
        log = os.path.join(run, 'log.twoPhaseEulerFoam')
        r = num(glob.glob(os.path.join(run, 'postProcessing/orificeFlux/0/*.dat'))[0])
        t = [x[0] for x in r]; q = [x[1]/thick for x in r]  # alphaRhoPhi sum, outward +, kg/s -> kg/s/m
        v = num(glob.glob(os.path.join(run, 'postProcessing/bedVolume/0/*.dat'))[0])
        tinv = [x[0] for x in v]; Minv = [x[1]*rhoP/thick for x in v]
    tend = t[-1]
    d = dts(log)
    t0 = tend/2                                             # second half of the run
    Qflux = window_mean(t, q, t0, tend)
    # inventory-based mean over the whole run (includes start-up)
    Qinv = (Minv[0] - Minv[-1])/(tinv[-1] - tinv[0])
    w = wall(run)
    out.append(dict(solver='granularDarcyFoam' if name=='granularDarcyFoam' else 'twoPhaseEulerFoam',
        variant=name, cells=1000, endTime=round(tend, 4), steps=len(d),
        dt_min=min(d), dt_mean=tend/len(d), dt_max=max(d),
        wall_s=round(w, 2), cpu_s=round(cpu(log), 2),
        wall_per_sim_s=round(w/tend, 1), cpu_per_sim_s=round(cpu(log)/tend, 1),
        Q_second_half=round(Qflux, 4), Q_inventory_whole_run=round(Qinv, 4),
        Q_analytical=round(Qan, 3), Q_over_analytical=round(Qflux/Qan, 4),
        Q_over_brief_3p8=round(Qflux/3.8, 4)))
with open(os.path.join(here, 'results.csv'), 'w', newline='') as f:
    wr = csv.DictWriter(f, fieldnames=list(out[0].keys())); wr.writeheader(); wr.writerows(out)
for o in out: print(o)
