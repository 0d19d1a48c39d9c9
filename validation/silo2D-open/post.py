#!/usr/bin/python3
"""Post-processing of runs/ -> *.csv and *.png in this folder (see README.md)."""
import os, re, math, csv, sys
import numpy as np
import matplotlib; matplotlib.use('Agg')
import matplotlib.pyplot as plt
here = os.path.dirname(os.path.abspath(__file__))
runs = os.path.join(here, 'runs')
RHO, G, T = 1500.0, 9.81, 1e-3
sys.path.insert(0, os.path.join(here, '..', '..', 'python'))
from gdf import records  # noqa: E402

def dat(name):
    a = records.read_flow(os.path.join(runs, name))
    return dict(t=a[:, 0], Qi=a[:, 1] / T, dis=a[:, 2], rem=a[:, 3], bal=a[:, 4], oth=a[:, 5] / T)

def steady(name):
    d = records.read_steady(os.path.join(runs, name))
    for k in ('Q', 'QMean', 'QStd', 'QMedian'):
        if k in d: d[k] /= T          # per metre of thickness
    return d

def exists(name):
    return records.has_steady(os.path.join(runs, name))

def wall(name):
    return float(open(os.path.join(runs, name, 'wall.txt')).read())

def exectimes(name):
    """(time, ExecutionTime = CPU s of the master, ClockTime = wall s) from the log."""
    t, e, w, cur = [], [], [], None
    for l in open(os.path.join(runs, name, 'log.granularDarcyFoam')):
        if l.startswith('Time = '): cur = float(l.split()[2])
        elif l.startswith('ExecutionTime') and cur is not None:
            s = l.split(); t.append(cur); e.append(float(s[2])); w.append(float(s[6])); cur = None
    return np.array(t), np.array(e), np.array(w)

def ncells(name):
    for l in open(os.path.join(runs, name, 'log.blockMesh')):
        m = re.search(r'nCells:\s*(\d+)', l)
        if m: return int(m.group(1))

def load(name):
    try: return open(os.path.join(runs, name, 'build.txt')).read().split('load average:')[1].split(',')[0].strip()
    except Exception: return ''

def wmean(d, t0, t1):
    m = (d['t'] >= t0) & (d['t'] <= t1)
    dt = np.diff(np.concatenate([[0], d['t']]))[m]
    return np.sum(d['Qi'][m] * dt) / np.sum(dt)

def wcsv(fn, hdr, rows):
    with open(os.path.join(here, fn), 'w', newline='') as f:
        w = csv.writer(f); w.writerow(hdr)
        for r in rows: w.writerow(r)
    print('wrote', fn)
    for r in [hdr] + rows: print('   ', r)

g = lambda x: float('%.5g' % x)

# ---- 1. scaling ------------------------------------------------------------
QKEY = 'QMean of the steady window of orificeMassFlow'
for PRE, SUF, DX in (('scale_D', '', 1.0), ('scaleFine_D', '_fine', 0.5)):
  Ds = [D for D in (4, 6, 8, 10, 12, 14) if exists(PRE + '%d' % D)]
  if Ds:
      rows, Qs = [], []
      for D in Ds:
          n = PRE + '%d' % D; s = steady(n); d = dat(n)
          Q = s.get('QMean', float('nan'))
          Qs.append(Q)
          C = Q / (RHO * math.sqrt(G) * (D * 1e-3) ** 1.5)
          rows.append([D, DX, 60, 80, s.get('found'), g(s.get('tStart', np.nan)), g(s.get('tEnd', np.nan)),
                       g(Q), g(s.get('Q', np.nan)), g(s.get('QStd', np.nan)), g(s.get('QHalvesDiff', np.nan)),
                       g(wmean(d, 0.08, d['t'][-1])), g(C), g(wall(n))])
      wcsv('scaling%s.csv' % SUF, ['D_mm', 'dx_mm', 'L_mm', 'fill_mm', 'steady_found', 'tStart_s', 'tEnd_s', 'QMean_kg_s_m',
                           'Qslope_kg_s_m', 'QStd_kg_s_m', 'QHalvesDiff', 'Qmean_0.08s-end', 'C_for_n1.5', 'wall_s'], rows)
      Dm = np.array(Ds) * 1e-3; Qs = np.array(Qs)
      fig, ax = plt.subplots(1, 2, figsize=(10, 4))
      if len(Ds) >= 2:
          n_, b_ = np.polyfit(np.log(Dm), np.log(Qs), 1)
          Cfit = math.exp(b_) / (RHO * math.sqrt(G))
          C15 = np.mean(Qs / (RHO * math.sqrt(G) * Dm ** 1.5))
          # Beverloo-type form with n = 1.5: Q^(2/3) linear in D -> C, D0 = k d
          sl, ic = np.polyfit(Dm, Qs ** (2 / 3), 1)
          D0 = -ic / sl; CB = sl ** 1.5 / (RHO * math.sqrt(G))
          txt = ('fit Q = C rho sqrt(g) D^n over D = %s mm (%s)\n'
                 'n %.4f\nC(n free) %.4f\nC(n=1.5, mean of Q/(rho sqrt(g) D^1.5)) %.4f\n'
                 'Beverloo form Q = C rho sqrt(g) (D - D0)^1.5: C %.4f  D0 %.3f mm (= %.2f d)\n'
                 % (Ds, QKEY, n_, Cfit, C15, CB, D0 * 1e3, D0 / 0.5e-3))
          for sub in ((6, 10, 14), (8, 10, 12, 14)):
              m = np.isin(Ds, sub)
              if m.sum() >= 2:
                  txt += 'n over D = %s mm only: %.4f\n' % ([D for D in Ds if D in sub], np.polyfit(np.log(Dm[m]), np.log(Qs[m]), 1)[0])
          txt += 'local exponents between neighbours: %s\n' % np.round(np.diff(np.log(Qs)) / np.diff(np.log(Dm)), 3)
          open(os.path.join(here, 'scaling_fit%s.txt' % SUF), 'w').write(txt)
          print(txt)
          DD = np.linspace(Dm.min() * 0.8, Dm.max() * 1.2, 50)
          ax[0].loglog(DD * 1e3, CB * RHO * math.sqrt(G) * np.maximum(DD - D0, 0) ** 1.5, 'b:',
                       label='Beverloo fit: C = %.2f, D0 = %.2f mm' % (CB, D0 * 1e3))
          DD = np.linspace(Dm.min() * 0.8, Dm.max() * 1.2, 50)
          ax[0].loglog(DD * 1e3, Cfit * RHO * math.sqrt(G) * DD ** n_, 'k-',
                       label='fit: Q = %.2f rho sqrt(g) D^%.3f' % (Cfit, n_))
          ax[0].loglog(DD * 1e3, 1.5 * RHO * math.sqrt(G) * DD ** 1.5, 'g--', label='C = 1.5, n = 1.5 (notes)')
      ax[0].loglog(Dm * 1e3, Qs, 'ro', label='granularDarcyFoam, L = 60 mm, dx = %g mm' % DX)
      ax[0].set_xlabel('D [mm]'); ax[0].set_ylabel('steady Q [kg/s per m]'); ax[0].legend(fontsize=8)
      ax[0].set_title('D^{3/2} scaling (2D, %g mm cells)' % DX)
      for D in Ds:
          d = dat(PRE + '%d' % D); ax[1].plot(d['t'], d['Qi'], lw=0.7, label='D = %d mm' % D)
          s = steady(PRE + '%d' % D)
          if s.get('found') == 'yes':
              ax[1].hlines(s['QMean'], s['tStart'], s['tEnd'], colors='k', lw=1.5)
      ax[1].set_xlabel('t [s]'); ax[1].set_ylabel('Q_i [kg/s per m]'); ax[1].legend(fontsize=8)
      ax[1].set_title('Q_i(t); black: steady window mean')
      fig.tight_layout(); fig.savefig(os.path.join(here, 'scaling%s.png' % SUF), dpi=120)

# ---- 1b. grid check: same window 0.08-0.12 s on both grids ------------------
rows = []
for D in (6, 10, 14):
    if exists('scaleFine_D%d' % D):
        qc = wmean(dat('scale_D%d' % D), 0.08, 0.12); qf = wmean(dat('scaleFine_D%d' % D), 0.08, 0.12)
        rows.append([D, g(qc), g(qf), g(qf / qc - 1), g(qc / (RHO * math.sqrt(G) * (D * 1e-3) ** 1.5)),
                     g(qf / (RHO * math.sqrt(G) * (D * 1e-3) ** 1.5)), g(wall('scaleFine_D%d' % D))])
if rows:
    wcsv('scaling_grid.csv', ['D_mm', 'Q_1mm_0.08-0.12s', 'Q_0.5mm_0.08-0.12s', 'rel_diff', 'C_1mm', 'C_0.5mm',
                              'wall_0.5mm_s'], rows)
    if len(rows) >= 2:
        Dg = np.array([r[0] for r in rows]) * 1e-3
        txt = ''
        for k, lab in ((1, '1 mm'), (2, '0.5 mm')):
            q = np.array([r[k] for r in rows])
            txt += 'window 0.08-0.12 s, dx %s, D = %s mm: n = %.4f\n' % (lab, [r[0] for r in rows],
                                                                      np.polyfit(np.log(Dg), np.log(q), 1)[0])
        open(os.path.join(here, 'scaling_grid_fit.txt'), 'w').write(txt); print(txt)

# ---- 2. fill height --------------------------------------------------------
cases2 = [(n, L) for n, L in (('scale_D10', 60), ('fill_D10_h50', 60), ('balance', 40)) if exists(n)]
if cases2:
    fig, ax = plt.subplots(2, 1, figsize=(8, 6), sharex=True)
    rows = []
    for n, L in cases2:
        d = dat(n); s = steady(n)
        h = d['rem'] / (RHO * L * 1e-3 * T) * 1e3     # mean fill height [mm]
        ax[0].plot(d['t'], d['Qi'], lw=0.7, label=n)
        ax[1].plot(d['t'], h, label=n)
        if s.get('found') == 'yes':
            i0 = np.searchsorted(d['t'], s['tStart']); i1 = min(np.searchsorted(d['t'], s['tEnd']), len(h) - 1)
            rows.append([n, L, 10, g(h[0]), s['found'], g(s['tStart']), g(s['tEnd']), g(h[i0]), g(h[i1]),
                         g(s['QMean']), g(s['QStd']), g(s['QHalvesDiff'])])
        else:
            rows.append([n, L, 10, g(h[0]), s.get('found'), '', '', '', '', '', '', ''])
    wcsv('fill.csv', ['case', 'L_mm', 'D_mm', 'h0_mm', 'steady_found', 'tStart_s', 'tEnd_s', 'h_at_tStart_mm',
                      'h_at_tEnd_mm', 'QMean_kg_s_m', 'QStd_kg_s_m', 'QHalvesDiff'], rows)
    ax[0].set_ylabel('Q_i [kg/s per m]'); ax[0].legend(fontsize=8)
    ax[1].set_ylabel('mean fill height = remaining/(rho L) [mm]'); ax[1].set_xlabel('t [s]')
    fig.tight_layout(); fig.savefig(os.path.join(here, 'fill.png'), dpi=120)

# ---- 2b. Q against the fill height over the whole discharge (balance run)
if exists('balance'):
    d = dat('balance'); h = d['rem'] / (RHO * 40e-3 * T) * 1e3
    dt = np.diff(np.concatenate([[0], d['t']]))
    rows = []
    for hi in range(40, 0, -5):
        m = (h <= hi) & (h > hi - 5) & (d['t'] > 0.06)   # after the start-up transient
        if m.sum():
            rows.append([hi, hi - 5, g(d['t'][m][0]), g(d['t'][m][-1]), m.sum(),
                         g(np.sum(d['Qi'][m] * dt[m]) / np.sum(dt[m])), g(d['Qi'][m].min()), g(d['Qi'][m].max())])
    wcsv('fill_bands.csv', ['h_from_mm', 'h_to_mm', 't_from_s', 't_to_s', 'samples', 'Qmean_kg_s_m', 'Qmin_kg_s_m',
                            'Qmax_kg_s_m'], rows)
    fig, ax = plt.subplots(figsize=(6, 4))
    m = d['t'] > 0.06
    ax.plot(h[m], d['Qi'][m], 'b-')
    ax.set_xlabel('mean fill height remaining/(rho L) [mm]'); ax.set_ylabel('Q_i [kg/s per m]')
    ax.set_title('L = 40 mm, D = 10 mm, filled to 40 mm, t > 0.06 s'); ax.invert_xaxis(); ax.grid(alpha=0.3)
    fig.tight_layout(); fig.savefig(os.path.join(here, 'fill_Q_vs_h.png'), dpi=120)

# ---- 3. mass balance -------------------------------------------------------
if exists('balance'):
    d = dat('balance'); s = steady('balance')
    M0 = d['rem'][0] + d['dis'][0]
    wcsv('balance.csv', ['case', 'tEnd_s', 'M0_kg', 'remaining_end_kg', 'remaining_fraction', 'max_abs_balanceError',
                         'max_abs_otherOutflow_kg_s_m', 'steps', 'QMean_kg_s_m'],
         [['balance', g(d['t'][-1]), g(M0), g(d['rem'][-1]), g(d['rem'][-1] / M0), g(np.max(np.abs(d['bal']))),
           g(np.max(np.abs(d['oth']))), len(d['t']), g(s.get('QMean', np.nan))]])

# ---- 4. serial vs parallel -------------------------------------------------
if exists('par_serial') and exists('par_np2'):
    rows = []
    for n, np_ in (('par_serial', 1), ('par_np2', 2), ('par_np2yield', 2)):
        if not exists(n): continue
        d = dat(n); s = steady(n)
        rows.append([n, np_, s.get('found'), g(s.get('tStart', np.nan)), g(s.get('tEnd', np.nan)), g(s.get('QMean', np.nan)),
                     g(s.get('Q', np.nan)), g(wmean(d, 0.08, 0.2)), len(d["t"]), g(wall(n)), g(np.max(np.abs(d["bal"]))), load(n)])
    for r in list(rows[1:]):
        rows.append(['rel_diff_%s_vs_serial' % r[0], '', '', '', '', g(r[5] / rows[0][5] - 1), g(r[6] / rows[0][6] - 1),
                     g(r[7] / rows[0][7] - 1), '', g(r[9] / rows[0][9]), '', ''])
    wcsv('parallel.csv', ['case', 'ranks', 'steady_found', 'tStart_s', 'tEnd_s', 'QMean_kg_s_m', 'Qslope_kg_s_m',
                          'Qmean_0.08-0.2s', 'steps', 'wall_s', 'max_abs_balanceError', 'load_avg_1min_at_end'], rows)

# ---- 5. benchmark ----------------------------------------------------------
rows = []
for n, np_ in (('bench_serial', 1), ('bench_np2', 2), ('bench_np2yield', 2)):
    if not exists(n): continue
    d = dat(n); t, e, w = exectimes(n)
    m = t >= 0.04; ns = m.sum() - 1; span = t[m][-1] - t[m][0]
    cpu = (e[m][-1] - e[m][0]) / span; clk = (w[m][-1] - w[m][0]) / span
    rows.append([n, np_, ncells(n), g(d['t'][-1]), len(d['t']), g(np.median(np.diff(d['t'])[len(d['t']) // 2:])),
                 g(wall(n)), g(wall(n) / d['t'][-1]), g(clk), g(cpu), g(1e6 * (e[m][-1] - e[m][0]) / ns / ncells(n) * np_),
                 load(n)])
for r in list(rows[1:]):
    rows.append(['speed-up serial/' + r[0], '', '', '', '', '', g(rows[0][6] / r[6]), g(rows[0][7] / r[7]),
                 g(rows[0][8] / r[8]), g(rows[0][9] / r[9]), '', ''])
if rows:
    wcsv('bench.csv', ['case', 'ranks', 'cells', 'tEnd_s', 'steps', 'deltaT_median_2nd_half_s', 'wall_s',
                       'wall_per_sim_s', 'wall_per_sim_s_t>0.04', 'masterCPU_per_sim_s_t>0.04',
                       'core_us_per_cell_step_t>0.04', 'load_avg_1min_at_end'], rows)
