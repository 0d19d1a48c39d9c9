#!/usr/bin/python3
"""Speed against accuracy from committed results: the 2D silo at three
mesh levels (stabilityMap, muI and BarkerGray) and the three gas models
(gasCost).  Error relative to the finest run of each family."""
import csv, os
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
here = os.path.dirname(os.path.abspath(__file__))
v = os.path.dirname(here)
rows = list(csv.DictReader(open(os.path.join(v, "stabilityMap", "results.csv"))))
pts = []
for law in ("muI", "BarkerGray"):
    rr = [r for r in rows if r["study"] == "rheology" and r["setting"].startswith(law + ",")]
    ref = min(rr, key=lambda r: float(r["setting"].split("dx ")[1].split()[0]))
    for r in rr:
        dx = float(r["setting"].split("dx ")[1].split()[0])
        err = (float(r["Q"]) - float(ref["Q"]))/float(ref["Q"])
        pts.append((f"2D {law} dx {dx:g} mm", float(r["wall"]), err))
gc = list(csv.DictReader(open(os.path.join(v, "gasCost", "results.csv"))))
ref = [r for r in gc if r["gasModel"] == "Forchheimer"][0]
for r in gc:
    err = (float(r["Q_kg_s_m"]) - float(ref["Q_kg_s_m"]))/float(ref["Q_kg_s_m"])
    pts.append((f"2D gasModel {r['gasModel']}", float(r["cpu_s"]), err))
with open(os.path.join(here, "pareto.csv"), "w") as f:
    f.write("run,time_s,error_vs_reference\n")
    for p in pts:
        f.write(f"{p[0]},{p[1]},{p[2]:.5f}\n")
fig, ax = plt.subplots(figsize=(7, 4.5))
for name, t, e in pts:
    m = "s" if "gasModel" in name else ("o" if "muI" in name else "^")
    ax.scatter(t, abs(e)*100 + 0.05, marker=m, s=50)
    ax.annotate(name, (t, abs(e)*100 + 0.05), fontsize=7, xytext=(4, 2), textcoords="offset points")
ax.set_xscale("log"); ax.set_yscale("log")
ax.set_xlabel("time [s] (wall for mesh levels, CPU for gas models; shared machine)")
ax.set_ylabel("|error in Q| vs reference [%] (+0.05 to show zero)")
ax.set_title("Speed vs accuracy, 2D silo (reference: 0.5 mm mesh / Forchheimer)")
ax.grid(alpha=0.3, which="both")
fig.tight_layout(); fig.savefig(os.path.join(here, "pareto.png"), dpi=110)
for p in pts:
    print(f"| {p[0]} | {p[1]:.1f} | {100*p[2]:+.2f} % |")
