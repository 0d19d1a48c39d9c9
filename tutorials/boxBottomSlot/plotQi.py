#!/usr/bin/python3
"""Plot the instantaneous granular mass flow rate Q_i(t) of a boxBottomSlot
run (orificeMassFlow function object), with the steady window and Q found by
the function object and the analytical model (Zhou et al. 2019, Eq. 23).

    plotQi.py [case [png]]      defaults: . and <case>/Qi.png
"""
import glob, os, sys
import numpy as np
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

case = sys.argv[1] if len(sys.argv) > 1 else "."
png = sys.argv[2] if len(sys.argv) > 2 else os.path.join(case, "Qi.png")
pp = os.path.join(case, "postProcessing", "orificeMassFlow")
dats = sorted(glob.glob(os.path.join(pp, "*", "orificeMassFlow.dat")))
if not dats:
    sys.exit(f"plotQi: no {pp}/<time>/orificeMassFlow.dat")
d = np.loadtxt(dats[0], comments="#", usecols=(0, 1), ndmin=2)
steady = {}
sf = os.path.join(os.path.dirname(dats[0]), "steadyFlow.dat")
if os.path.exists(sf):
    for line in open(sf):
        w = line.split("//")[0].split()
        if len(w) >= 2 and not line.startswith("#"):
            steady[w[0]] = w[1]

fig, ax = plt.subplots(figsize=(7, 4.2))
ax.plot(d[:, 0], 1e3*d[:, 1], lw=1, label="$Q_i(t)$ simulated")
if steady.get("found") == "yes":
    t0, t1, Q = (float(steady[k]) for k in ("tStart", "tEnd", "Q"))
    ax.axvspan(t0, t1, color="0.9", label="steady window")
    ax.hlines(1e3*Q, t0, t1, colors="C0", linestyles="--",
              label=f"steady Q = {1e3*Q:.1f} g/s")
if "QModel" in steady:
    Qm = float(steady["QModel"])
    ax.axhline(1e3*Qm, color="C3", ls=":",
               label=f"analytical (Eq. 23) = {1e3*Qm:.1f} g/s")
ax.set_xlabel("t [s]")
ax.set_ylabel("$Q_i$ [g/s]")
ax.set_ylim(bottom=0)
ax.set_title("cylinder L 60, D 10 mm, d 538 um, Q$_{air}$ 12 L/min", fontsize=10)
ax.legend(loc="lower right", fontsize=8)
fig.tight_layout()
fig.savefig(png, dpi=120)
print(f"plotQi: wrote {png}")
