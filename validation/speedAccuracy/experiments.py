#!/usr/bin/python3
"""Speed against accuracy for row 1 (cylinder L 60, bottom disk D 10 mm,
d 538 um, Q_air 12 L/min), measured two ways: against the experiments
(Eq. 23 with Table I row 1's fitted parameters, 48.01 g/s) and against the
finest mesh of the same model.  Reads the committed results of
validation/row13D (the paper's continuum, 3D and axi, Darcy and
Forchheimer) and validation/dilatancy (PailhaPouliquen b 0.7 and today's
continuum with today's numerics, axi and 3D at several meshes; and the
outlet-column probe, siloMesh -outlet 10 with b 0.54, axi).

    validation/speedAccuracy/experiments.py   -> pareto_experiment.png,
                                                  experiments.csv, a table
"""
import csv, os
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

here = os.path.dirname(os.path.abspath(__file__))
v = os.path.dirname(here)
r3 = {r["name"]: r for r in csv.DictReader(open(os.path.join(v, "row13D", "results.csv")))}
rd = {r["name"]: r for r in csv.DictReader(open(os.path.join(v, "dilatancy", "results.csv")))}

# family -> [(label, result row)], finest mesh last
F = {
    "continuum 3D, fixed 0.2 s (row13D)": [(f"dx {dx}", r3.get(f"row1-dx{dx}")) for dx in (6, 4, 3, 2)],
    "continuum 3D Darcy, fixed 0.2 s": [(f"dx {dx}", r3.get(f"row1-dx{dx}-Darcy")) for dx in (6, 4, 3, 2)],
    "continuum axi, steady stop": [(f"dx {dx}", rd.get(f"meshnone-row1-q12-dx{dx}")) for dx in (2, 1, 0.5)],
    "dilatant axi (b 0.7), steady stop": [("dx 2", rd.get("mesh-row1-q12-dx2")),
                                          ("dx 1", rd.get("pred-row1-q12")),
                                          ("dx 0.5", rd.get("mesh-row1-q12-dx0.5"))],
    "dilatant 3D (b 0.7), steady stop": [("dx 6", rd.get("mesh3D-row1-q12-dx6")),
                                         ("dx 4", rd.get("pred-row1-3D-q12")),
                                         ("dx 3", rd.get("mesh3D-row1-q12-dx3"))],
    "dilatant axi, Macdonald (main job)": [("dx 2", rd.get("macmesh-row1-q12-dx2")),
                                           ("dx 1", rd.get("mac-row1-q12")),
                                           ("dx 0.5", rd.get("macmesh-row1-q12-dx0.5"))],
    "dilatant 3D, Macdonald (3D tutorial)": [("dx 6", rd.get("macmesh3D-row1-q12-dx6")),
                                             ("dx 4", rd.get("mac3D-row1-q12")),
                                             ("dx 3", rd.get("macmesh3D-row1-q12-dx3"))],
    "dilatant axi + outlet column, b 0.54 (probe)": [
        ("dx 2", rd.get("outlet10-b0.54-row1-q12-dx2")),
        ("dx 1", rd.get("outlet10-b0.54-row1-q12")),
        ("dx 0.5", rd.get("outlet10-b0.54-row1-q12-dx0.5"))],
}
pts = []
for fam, runs in F.items():
    runs = [(lab, r) for lab, r in runs if r and r.get("Q") and r.get("rc", "0") == "0"]
    if not runs:
        continue
    qf = float(runs[-1][1]["Q"])
    for lab, r in runs:
        q, qm = float(r["Q"]), float(r["QModel"])
        pts.append(dict(family=fam, mesh=lab, cells=r["cells"], cpu=float(r["cpu"]),
                        Q=q, vs_experiment=q/qm - 1, vs_finest=q/qf - 1))
with open(os.path.join(here, "experiments.csv"), "w") as f:
    w = csv.DictWriter(f, fieldnames=list(pts[0]))
    w.writeheader()
    for p in pts:
        w.writerow({k: (f"{x:.5g}" if isinstance(x, float) else x) for k, x in p.items()})

fig, axs = plt.subplots(1, 2, figsize=(11, 4.6), sharex=True)
mk = dict(zip(F, ("s", "v", "D", "o", "^", "P", "X", "*")))
for fam in F:
    pp = [p for p in pts if p["family"] == fam]
    if not pp:
        continue
    for ax, key in zip(axs, ("vs_experiment", "vs_finest")):
        l, = ax.plot([p["cpu"] for p in pp], [100*abs(p[key]) + 0.05 for p in pp],
                     marker=mk[fam], ls="-", label=fam)
        for p in pp:
            ax.annotate(p["mesh"], (p["cpu"], 100*abs(p[key]) + 0.05), fontsize=6,
                        xytext=(3, 3), textcoords="offset points", color=l.get_color())
for ax, t in zip(axs, ("|Q / Eq. 23 (Table I fit to the experiments) - 1| [%]",
                       "|Q / Q(finest mesh of the same model) - 1| [%]")):
    ax.set_xscale("log"); ax.set_yscale("log"); ax.grid(alpha=0.3, which="both")
    ax.set_xlabel("solver CPU [s] (shared 2-core machine)"); ax.set_ylabel(t, fontsize=8)
axs[0].legend(fontsize=7)
fig.suptitle("Row 1, 12 L/min: error against the experiments and against mesh refinement "
             "(+0.05 % to show zero)", fontsize=9)
fig.tight_layout(); fig.savefig(os.path.join(here, "pareto_experiment.png"), dpi=110)
print("| model | mesh | cells | CPU [s] | Q [g/s] | vs Eq. 23 | vs finest mesh |")
print("|---|---|---|---|---|---|---|")
for p in pts:
    print(f"| {p['family']} | {p['mesh']} | {p['cells']} | {p['cpu']:.1f} | {1e3*p['Q']:.2f} | "
          f"{100*p['vs_experiment']:+.1f} % | {100*p['vs_finest']:+.1f} % |")
