#!/usr/bin/python3
"""Plots and tables of validation/row1Axi/results.csv: Q against Q_air
(simulation, Eq. 23 via siloFlowRate, Eq. 3) and speed against accuracy."""
import csv, io, os, subprocess
import numpy as np
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
here = os.path.dirname(os.path.abspath(__file__))
rows = list(csv.DictReader(open(os.path.join(here, "results.csv"))))
def f(r, k):
    try: return float(r[k])
    except (ValueError, KeyError): return float("nan")

fig, ax = plt.subplots(figsize=(6.6, 4.6))
qq = np.linspace(0, 25, 26)
print("| d [um] | Q_air [L/min] | Q sim [g/s] | Q Eq. 23 [g/s] | sim/model - 1 | Re_p | inertial share |")
print("|---|---|---|---|---|---|---|")
for d, col in ((190e-6, "tab:blue"), (538e-6, "tab:red"), (1129e-6, "tab:green")):
    txt = subprocess.run(["siloFlowRate", "-silo", "cylinderBottomDisk", "-d", f"{d:g}", "-csv",
                          "-Qair", ",".join(f"{q/6e4:.8g}" for q in qq)],
                         capture_output=True, text=True, check=True).stdout
    model = [float(r["Q [kg/s]"]) for r in csv.DictReader(io.StringIO(txt))]
    ax.plot(qq, np.array(model)*1e3, "--", color=col, label=f"Eq. (23), d = {d*1e6:.0f} um")
    rr = sorted([r for r in rows if r["name"].startswith("sweep") and abs(f(r, "d") - d) < 1e-9],
                key=lambda r: f(r, "Qair_lpm"))
    ax.plot([f(r, "Qair_lpm") for r in rr], [f(r, "Q")*1e3 for r in rr], "o-", color=col,
            label=f"granularDarcyFoam axi, d = {d*1e6:.0f} um")
    for r in rr:
        print(f"| {d*1e6:.0f} | {f(r,'Qair_lpm'):g} | {f(r,'Q')*1e3:.2f} | {f(r,'QModel')*1e3:.2f} | "
              f"{100*f(r,'QModelDiff'):+.1f} % | {r.get('Rep','')} | {r.get('inertialShare','')} |")
ax.plot(qq, 2500*0.6*qq/6e4*1e3, "k:", lw=0.8, label=r"$Q=\rho_p\phi_b Q_{air}$ (Eq. 3)")
ax.set_xlabel(r"$Q_{air}$ [L/min]"); ax.set_ylabel("Q [g/s]"); ax.set_ylim(0, 250)
ax.set_title("Row 1 silo (L 60, D 10 mm): axisymmetric simulation vs Eq. (23)")
ax.legend(fontsize=7); ax.grid(alpha=0.3)
fig.tight_layout(); fig.savefig(os.path.join(here, "Q_vs_Qair.png"), dpi=110)

# speed against accuracy, d 538 um at 12 L/min
lv = [r for r in rows if (r["name"].startswith("level") or r["name"] == "sweep-d538-q12")]
ref = [r for r in lv if r["name"] == "level-dx0.5"]
if ref:
    Qref = f(ref[0], "Q")
    print("\n| run | cells | CPU [s] | Q [g/s] | error vs axi dx 0.5 mm |")
    print("|---|---|---|---|---|")
    pts = []
    for r in sorted(lv, key=lambda r: -f(r, "cpu")):
        lab = ("axi dx %g mm, %s" % (f(r, "dx"), r["gas"]))
        e = (f(r, "Q") - Qref)/Qref
        pts.append((lab, f(r, "cpu"), e))
        print(f"| {lab} | {r.get('cells','')} | {f(r,'cpu'):.0f} | {f(r,'Q')*1e3:.2f} | {100*e:+.2f} % |")
    m = f(ref[0], "QModel")
    pts.append(("analytical Eq. (23)", 0.01, (m - Qref)/Qref))
    print(f"| analytical Eq. (23) | - | < 0.01 | {m*1e3:.2f} | {100*(m-Qref)/Qref:+.1f} % |")
    fig, ax = plt.subplots(figsize=(6.4, 4.3))
    for lab, t, e in pts:
        ax.scatter(t, abs(e)*100 + 0.05, s=45)
        ax.annotate(lab, (t, abs(e)*100 + 0.05), fontsize=7, xytext=(4, 3), textcoords="offset points")
    ax.set_xscale("log"); ax.set_yscale("log")
    ax.set_xlabel("CPU time [s]"); ax.set_ylabel("|Q - Q(axi, dx 0.5 mm)| / Q [%] (+0.05)")
    ax.set_title("Row 1 at 12 L/min, d 538 um: speed vs accuracy"); ax.grid(alpha=0.3, which="both")
    fig.tight_layout(); fig.savefig(os.path.join(here, "pareto_row1.png"), dpi=110)
