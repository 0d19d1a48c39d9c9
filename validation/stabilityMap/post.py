#!/usr/bin/python3
"""Plots and the markdown table of validation/stabilityMap/results.csv."""
import csv, os
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

here = os.path.dirname(os.path.abspath(__file__))
rows = list(csv.DictReader(open(os.path.join(here, "results.csv"))))
# verdict as in run.py: exit 0, steady window with halves within 5 %, no
# grains through the top (round-off < 1e-9 kg/s/m)
for r in rows:
    try:
        ok = (r["rc"] == "0" and r.get("steady") == "yes" and abs(float(r["halves"])) < 0.05
              and float(r["topOut"]) < 1e-9)
    except ValueError:
        ok = False
    r["verdict"] = "stable plateau" if ok else ("failed" if r["rc"] != "0" else "no plateau")
def f(r, k, fmt="{:.3g}"):
    v = r.get(k, "")
    try:
        return fmt.format(float(v))
    except ValueError:
        return v or "-"
print("| study | setting | verdict | Q [kg/s/m] | halves | max Qi | grains out of top [kg/s/m] | max alpha | ill-posed share | Picard max/mean | Re_p | inertial share | steps | wall [s] |")
print("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|")
for r in rows:
    pic = f"{r.get('picardMax') or '-'}/{r.get('picardMean') or '-'}"
    print(f"| {r['study']} | {r['setting']} | {r['verdict']} | {f(r,'Q','{:.3f}')} | {f(r,'halves','{:.3f}')} | "
          f"{f(r,'QiMax','{:.2f}')} | {f(r,'topOut','{:.2g}')} | {f(r,'alphaMax','{:.6f}')} | {f(r,'illPosed','{:.2f}')} | "
          f"{pic} | {f(r,'Rep','{:.3g}')} | {f(r,'inertialShare','{:.3g}')} | {r['steps']} | {r['wall']} |")

fig, axs = plt.subplots(1, 3, figsize=(13, 4))
def panel(ax, study, xkey, xlabel, logx=False):
    rr = [r for r in rows if r["study"] == study]
    xs, qs, cs = [], [], []
    for r in rr:
        x = float(r["setting"].split()[1]) if xkey == "setting1" else None
        xs.append(x); qs.append(float(r["Q"]) if r.get("Q") else float("nan"))
        cs.append("tab:green" if r["verdict"] == "stable plateau" else "tab:red")
    ax.scatter(xs, [q if q == q else 0 for q in qs], c=cs, s=40, zorder=3)
    ax.plot(xs, qs, "k-", lw=0.6)
    if logx: ax.set_xscale("log")
    ax.set_xlabel(xlabel); ax.set_ylabel("steady Q [kg/s per m]"); ax.grid(alpha=0.3)
panel(axs[0], "etaMax", "setting1", r"$\eta_{max}$ / ($\rho_b\sqrt{gL^3}$)", logx=True)
axs[0].set_title("viscosity cap (green: plateau, red: failed)")
panel(axs[1], "Courant", "setting1", "maxCo")
axs[1].set_title("time step (maxCo 2: floating-point error)")
rr = [r for r in rows if r["study"] == "rheology"]
for law, m in (("muI", "o"), ("BarkerGray", "s")):
    pts = [(float(r["setting"].split("dx ")[1].split()[0]), float(r["Q"])) for r in rr
           if r["setting"].startswith(law + ",") and r.get("Q")]
    pts.sort()
    axs[2].plot([p[0] for p in pts], [p[1] for p in pts], marker=m, label=law)
axs[2].set_xlabel("cell size [mm]"); axs[2].set_ylabel("steady Q [kg/s per m]")
axs[2].set_title("plain vs regularised mu(I) under refinement"); axs[2].legend(); axs[2].grid(alpha=0.3)
axs[2].invert_xaxis()
fig.tight_layout()
fig.savefig(os.path.join(here, "stability.png"), dpi=110)
print("\nwrote stability.png")
