#!/usr/bin/python3
"""Fig. 2(c) of Zhou et al. (2019) from the analytical model: Q against Q_air
for the cylindrical silo L = 60 mm, D = 10 mm (Table I row 1), the seven bead
sizes of the paper, Q_air from 0 to 50 L/min.  Calls siloFlowRate -csv.

    validation/analytical/fig2.py [outdir]
"""
import csv, io, os, subprocess, sys
import numpy as np
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

here = os.path.dirname(os.path.abspath(__file__))
out = sys.argv[1] if len(sys.argv) > 1 else here
beads_um = [124, 190, 375, 538, 762, 1129, 1347]
qair_lpm = np.linspace(0, 50, 26)
qair = qair_lpm/6e4
rows = []
for d in beads_um:
    txt = subprocess.run(
        ["siloFlowRate", "-silo", "cylinderBottomDisk", "-d", f"{d*1e-6:g}",
         "-Qair", ",".join(f"{q:.8g}" for q in qair), "-csv"],
        check=True, capture_output=True, text=True).stdout
    for r in csv.DictReader(io.StringIO(txt)):
        rows.append((d, float(r["Qair [m3/s]"]), float(r["Q [kg/s]"]),
                     float(r["Q0 [kg/s]"]), float(r["Qtilde"]),
                     float(r["Nv"]), float(r["Ni"])))

with open(os.path.join(out, "fig2_analytical.csv"), "w") as f:
    f.write("d [m],Qair [m3/s],Q [kg/s],Q0 [kg/s],Qtilde,Nv,Ni\n")
    for r in rows:
        f.write(f"{r[0]*1e-6:g},{r[1]:.8g},{r[2]:.8g},{r[3]:.8g},"
                f"{r[4]:.6g},{r[5]:.6g},{r[6]:.6g}\n")

print("Analytical model, cylinder L = 60 mm, D = 10 mm (Table I row 1), "
      "phib 0.6: Q [g/s]")
sel = [0, 6, 12, 24, 36, 50]
print("d [um] | Q0 [g/s] | " + " | ".join(f"{q:>5g} L/min" for q in sel))
for d in beads_um:
    rr = [r for r in rows if r[0] == d]
    vals = [np.interp(q/6e4, [r[1] for r in rr], [r[2] for r in rr]) for q in sel]
    print(f"{d:6d} | {rr[0][3]*1e3:8.2f} | "
          + " | ".join(f"{v*1e3:11.2f}" for v in vals))

fig, ax = plt.subplots(figsize=(6.4, 4.6))
for d in beads_um:
    rr = [r for r in rows if r[0] == d]
    ax.plot([r[1]*6e4 for r in rr], [r[2]*1e3 for r in rr], label=f"d = {d} µm")
ax.plot(qair_lpm, 2500*0.6*qair*1e3, "k--", lw=0.8,
        label=r"$Q = \rho_p\phi_b Q_{air}$ (Eq. 3)")
ax.set_xlabel(r"$Q_{air}$ [L/min]")
ax.set_ylabel(r"$Q$ [g/s]")
ax.set_ylim(0, 200)
ax.set_title("Analytical model, Eq. (23): cylinder L = 60 mm, D = 10 mm")
ax.legend(fontsize=8)
ax.grid(alpha=0.3)
fig.tight_layout()
png = os.path.join(out, "fig2_analytical.png")
fig.savefig(png, dpi=120)
print(f"wrote {png} and fig2_analytical.csv")
