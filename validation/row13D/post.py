#!/usr/bin/python3
"""Post-processing of validation/row13D (run.py): tables.md and the plots.
Reads results.csv here, ../row1Axi/results.csv (the axi d = 538 um sweep and
the axi dx 0.5 mm level) and the runs/ folders (axial pf profiles; their
slopes are kept in axis.csv, so a clone without the folders rebuilds the
same tables)."""
import csv, glob, math, os, sys
import numpy as np
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(here, "..", "analytical"))
import reference_model as rm

def load(path):
    return [r for r in csv.DictReader(open(path))] if os.path.exists(path) else []

R = {r["name"]: r for r in load(os.path.join(here, "results.csv"))}
AX = {r["name"]: r for r in load(os.path.join(here, "..", "row1Axi", "results.csv"))}
f = lambda r, k: float(r[k]) if r.get(k) not in (None, "") else float("nan")
out = []

# ---- 1. speed against accuracy, row 1 at 12 L/min ----------------------------
ref = R.get("row1-dx2")
Qref = f(ref, "Q") if ref else float("nan")
rows = []
for n, lab in [("row1-dx2", "3D dx 2 / refine 1 mm, Forchheimer"),
               ("row1-dx3", "3D dx 3 / 1.5 mm, Forchheimer"),
               ("row1-dx4", "3D dx 4 / 2 mm, Forchheimer (tutorial default)"),
               ("row1-dx6", "3D dx 6 / 3 mm, Forchheimer"),
               ("row1-dx2-Darcy", "3D dx 2 / 1 mm, Darcy"),
               ("row1-dx3-Darcy", "3D dx 3 / 1.5 mm, Darcy"),
               ("row1-dx4-Darcy", "3D dx 4 / 2 mm, Darcy"),
               ("row1-dx6-Darcy", "3D dx 6 / 3 mm, Darcy"),
               ("axi-dx0.5", "axi dx 0.5 mm, Forchheimer"),
               ("axi-dx1", "axi dx 1 mm, Forchheimer (main job)"),
               ("axi-dx2", "axi dx 2 mm, Forchheimer"),
               ("axi-dx0.5-Darcy", "axi dx 0.5 mm, Darcy"),
               ("axi-dx1-Darcy", "axi dx 1 mm, Darcy"),
               ("axi-dx2-Darcy", "axi dx 2 mm, Darcy")]:
    if n in R and R[n].get("Q"):
        r = R[n]
        rows.append((lab, n, int(r["cells"] or 0), f(r, "cpu"), f(r, "wall"), f(r, "maxRSS_MB"),
                     f(r, "Q"), f(r, "Q")/Qref - 1, int(r["steps"] or 0), r.get("nonOrthMax", "")))
Qm = rm.model("cylinderBottomDisk", 2e-4)["Q"]
out.append("## Row 1 at 12 L/min: speed against accuracy (end time 0.1 s)\n")
out.append("Error relative to the finest 3D run (dx 2 / refine 1 mm). CPU is the solver's "
           "ExecutionTime for 0.1 s of discharge; memory is the peak resident set of Allrun's "
           "largest process.\n")
out.append("| run | cells | max non-orth [deg] | steps | CPU [s] | CPU/step [s] | peak RSS [MB] | Q [g/s] | error vs finest 3D |")
out.append("|---|---|---|---|---|---|---|---|---|")
for lab, n, cells, cpu, wall, rss, Q, err, steps, no in rows:
    out.append(f"| {lab} | {cells} | {no} | {steps} | {cpu:.0f} | {cpu/max(steps,1):.3f} | {rss:.0f} | "
               f"{1e3*Q:.2f} | {100*err:+.2f} % |")
QmD = rm.model("cylinderBottomDisk", 2e-4, darcy=True)["Q"]
out.append(f"| analytical Eq. (23), Table I row 1 | - | - | - | < 0.01 | - | - | {1e3*Qm:.2f} | "
           f"{100*(Qm/Qref-1):+.1f} % |")
out.append(f"| analytical Eq. (23), Darcy (`validation/analytical/reference_model.py`, darcy=True) | - | - | - | < 0.01 | - | - | {1e3*QmD:.2f} | "
           f"{100*(QmD/Qref-1):+.1f} % |\n")

plt.figure(figsize=(6, 4.2))
for lab, n, cells, cpu, wall, rss, Q, err, steps, no in rows:
    if n == "row1-dx2":
        continue
    mk = "o" if n.startswith("row1") else "s"
    col = "C0" if "Darcy" not in n else "C3"
    if n.startswith("axi"):
        col = "C2" if "Darcy" not in n else "C1"
    plt.loglog(cpu, max(abs(err), 1e-4), mk, color=col)
    if "Darcy" not in n:
        plt.annotate(n, (cpu, max(abs(err), 1e-4)), fontsize=7, xytext=(3, 3), textcoords="offset points")
plt.text(2, 0.3, "Darcy, every mesh, 3D and axi: -21 to -23 %", fontsize=7, color="C3")
plt.loglog(1e-3, abs(QmD/Qref - 1), "v", color="grey")
plt.annotate("Eq. (23) Darcy", (1e-3, abs(QmD/Qref - 1)), fontsize=7, xytext=(5, 2), textcoords="offset points")
plt.loglog(1e-3, abs(Qm/Qref - 1), "k^")
plt.annotate("Eq. (23)", (1e-3, abs(Qm/Qref - 1)), fontsize=7, xytext=(5, -8), textcoords="offset points")
plt.axhline(0.02, color="grey", lw=0.5, ls="--")
plt.xlabel("solver CPU for 0.1 s of discharge [s]")
plt.ylabel("|Q / Q(3D dx 2 mm) - 1|")
plt.title("Row 1, d = 538 um, 12 L/min: 3D (o), axi (s), model (^)\nblue/green Forchheimer, red/orange Darcy", fontsize=9)
plt.tight_layout(); plt.savefig(os.path.join(here, "pareto_row1_3D.png"), dpi=120); plt.close()

# ---- 2. cost growth -----------------------------------------------------------
lv = [(int(R[n]["cells"]), f(R[n], "cpu")/int(R[n]["steps"])) for n in
      ("row1-dx6", "row1-dx4", "row1-dx3", "row1-dx2") if n in R and R[n].get("steps")]
if len(lv) >= 3:
    c, t = np.array(lv).T
    k, b = np.polyfit(np.log(c), np.log(t), 1)
    out.append("## Cost growth (3D, Forchheimer)\n")
    out.append(f"CPU per time step grows as cells^{k:.2f} over {int(c.min())}-{int(c.max())} cells "
               "(log-log fit). The number of steps also grows, as 1/refine (Courant limit).\n")
    plt.figure(figsize=(4.5, 3.5))
    plt.loglog(c, t, "o-"); plt.loglog(c, np.exp(b)*c**k, "k:", label=f"cells^{k:.2f}")
    plt.xlabel("cells"); plt.ylabel("CPU per step [s]"); plt.legend(); plt.tight_layout()
    plt.savefig(os.path.join(here, "cost_growth.png"), dpi=120); plt.close()

# ---- 3. parallel --------------------------------------------------------------
if "par-serial" in R and "par-2ranks" in R:
    s, p = R["par-serial"], R["par-2ranks"]
    out.append("## Parallel (3D dx 3 / 1.5 mm, 0.05 s, nothing else running)\n")
    out.append("| ranks | wall [s] | solver CPU (rank 0) [s] | Q [g/s] |")
    out.append("|---|---|---|---|")
    for r in (s, p):
        out.append(f"| {r['ranks']} | {f(r, 'wall'):.0f} | {f(r, 'cpu'):.0f} | {1e3*f(r, 'Q'):.3f} |")
    out.append(f"\nSpeed-up (Allrun wall time, meshing included): {f(s, 'wall')/f(p, 'wall'):.2f}; "
               f"solver: {f(s, 'cpu')/f(p, 'cpu'):.2f}. Q differs by "
               f"{100*(f(p, 'Q')/f(s, 'Q')-1):+.3f} %.\n")

# ---- 4. Q against Q_air, effective A ------------------------------------------
def fitA(name, q0sim, qa, qsim, d=538e-6):
    """C (Q0) and A of Eq. (23) so that the model gives q0sim at Q_air = 0 and
    qsim at qa (closed top in both)."""
    C0 = rm.PRESETS[name]["C"]
    def withC(C, A, q):
        rm.PRESETS[name]["C"] = C
        try:
            return rm.model(name, q, d=d, A=A)["Q"]
        finally:
            rm.PRESETS[name]["C"] = C0
    def Cfor(A):
        lo, hi = 0.05, 5.0
        for _ in range(60):
            mid = 0.5*(lo + hi)
            lo, hi = (mid, hi) if withC(mid, A, 0.0) < q0sim else (lo, mid)
        return 0.5*(lo + hi)
    lo, hi = 0.01, 20.0
    g = lambda A: withC(Cfor(A), A, qa) - qsim
    if g(lo)*g(hi) > 0:
        return float("nan"), float("nan")
    for _ in range(50):
        mid = math.sqrt(lo*hi)
        lo, hi = (mid, hi) if g(lo)*g(mid) > 0 else (lo, mid)
    A = math.sqrt(lo*hi)
    return A, Cfor(A)

sw3 = {0: R.get("row1-dx4-q0"), 6: R.get("row1-dx4-q6"), 12: R.get("row1-dx4"), 24: R.get("row1-dx4-q24")}
swA = {q: AX.get(f"sweep-d538-q{q}") for q in (0, 6, 12, 24)}
if "axi-dx1-q0" in R:          # 0.3 s: the closed-top start is slow
    swA[0] = R["axi-dx1-q0"]
out.append("## Row 1: Q against Q_air, and the effective A (d = 538 um)\n")
out.append("A (and C, i.e. Q0) of Eq. (23) fitted so that the model passes through the simulated "
           "Q at Q_air = 0 and at the given Q_air. The paper's 2D simulations gave A = 0.68; "
           "Table I's C0 = 0.69.\n")
out.append("| Q_air [L/min] | 3D dx 4 Q [g/s] | axi dx 1 Q [g/s] | 3D/axi - 1 | Eq. 23 [g/s] | A 3D | C 3D | A axi | C axi |")
out.append("|---|---|---|---|---|---|---|---|---|")
pts3, ptsA = [], []
for q in (0, 6, 12, 24):
    a, b = sw3[q], swA[q]
    Q3 = f(a, "Q") if a else float("nan"); QA = f(b, "Q") if b else float("nan")
    Qe = rm.model("cylinderBottomDisk", q/6e4)["Q"]
    A3 = C3 = AA = CA = float("nan")
    if q > 0 and sw3[0] and a:
        A3, C3 = fitA("cylinderBottomDisk", f(sw3[0], "Q"), q/6e4, Q3)
    if q > 0 and swA[0] and b:
        AA, CA = fitA("cylinderBottomDisk", f(swA[0], "Q"), q/6e4, QA)
    pts3.append((q, Q3)); ptsA.append((q, QA))
    out.append(f"| {q} | {1e3*Q3:.2f} | {1e3*QA:.2f} | {100*(Q3/QA-1):+.1f} % | {1e3*Qe:.2f} | "
               f"{A3:.2f} | {C3:.2f} | {AA:.2f} | {CA:.2f} |")
out.append("")
out.append("Q_air = 0 runs go to 0.3 s (closed top: the flow starts only once air comes in through "
           "the orifice); the others to 0.1 s (3D) and 0.12 s (axi, `../row1Axi`).\n")
extra = [(n, l) for n, l in (("row1-dx3-q0", "3D dx 3 / 1.5 mm"), ("axi-dx1-q0", "axi dx 1 mm"),
                              ("row1-dx4-q0", "3D dx 4 / 2 mm")) if n in R and R[n].get("Q")]
if extra:
    out.append("Q_air = 0 at two resolutions: " + "; ".join(
        f"{l} {1e3*f(R[n], 'Q'):.2f} g/s (halves differ {100*f(R[n], 'QHalvesDiff'):.1f} %)" for n, l in extra) + ".\n")
qq = np.linspace(0, 26, 100)
plt.figure(figsize=(5, 4))
plt.plot(qq, [1e3*rm.model("cylinderBottomDisk", x/6e4)["Q"] for x in qq], "k-", label="Eq. (23), Table I (paper's fit)")
plt.plot(*zip(*[(q, 1e3*v) for q, v in pts3]), "o", label="3D, dx 4 / 2 mm")
plt.plot(*zip(*[(q, 1e3*v) for q, v in ptsA]), "s", mfc="none", label="axi, dx 1 mm")
plt.xlabel("Q_air [L/min]"); plt.ylabel("Q [g/s]"); plt.legend(fontsize=8)
plt.title("Row 1, L 60 mm, D 10 mm, d 538 um (Fig. 2c)", fontsize=9)
plt.tight_layout(); plt.savefig(os.path.join(here, "Q_vs_Qair_row1.png"), dpi=120); plt.close()

# ---- 5. lateral orifices (Fig. 9) ---------------------------------------------
out.append("## Lateral orifices (Fig. 9): rows 2 and 3, 3D dx 4 / 2 mm, d = 538 um\n")
out.append("| row | Q_air [L/min] | Q sim [g/s] | Q Eq. 23 [g/s] | sim/model - 1 | A | C |")
out.append("|---|---|---|---|---|---|---|")
plt.figure(figsize=(5, 4))
for row, preset, col in (("row2", "cylinderLateralDisk", "C0"), ("row3", "cylinderLateralSlot", "C1")):
    pts = []
    q0 = R.get(f"{row}-dx4-q0")
    for q in (0, 6, 12, 24):
        r = R.get(f"{row}-dx4-q{q}")
        if not r or not r.get("Q"):
            continue
        Q = f(r, "Q"); Qe = rm.model(preset, q/6e4)["Q"]
        A = C = float("nan")
        if q > 0 and q0:
            A, C = fitA(preset, f(q0, "Q"), q/6e4, Q)
        pts.append((q, Q))
        out.append(f"| {row} {preset} | {q} | {1e3*Q:.2f} | {1e3*Qe:.2f} | {100*(Q/Qe-1):+.1f} % | {A:.2f} | {C:.2f} |")
    plt.plot(qq, [1e3*rm.model(preset, x/6e4)["Q"] for x in qq], "-", color=col, label=f"Eq. (23) {row} ({preset})")
    if pts:
        plt.plot(*zip(*[(q, 1e3*v) for q, v in pts]), "o", color=col, label=f"3D {row}")
out.append("")
chk = [(row, R[f"{row}-dx3-q12"], R.get(f"{row}-dx4-q12")) for row in ("row2", "row3")
       if f"{row}-dx3-q12" in R and R[f"{row}-dx3-q12"].get("Q")]
if chk:
    out.append("Mesh check at 12 L/min (dx 3 / refine 1.5 mm against dx 4 / 2 mm): " + "; ".join(
        f"{row} {1e3*f(a, 'Q'):.2f} g/s against {1e3*f(b, 'Q'):.2f} ({100*(f(b, 'Q')/f(a, 'Q')-1):+.1f} %), "
        f"{a['cells']} cells, {f(a, 'cpu'):.0f} s CPU" for row, a, b in chk) + ".\n")
plt.xlabel("Q_air [L/min]"); plt.ylabel("Q [g/s]"); plt.legend(fontsize=7)
plt.title("Lateral orifices (Fig. 9), d 538 um", fontsize=9)
plt.tight_layout(); plt.savefig(os.path.join(here, "fig9_lateral.png"), dpi=120); plt.close()

# ---- 6. pore pressure along the axis (Fig. 3b) ---------------------------------
def profile(case):
    fs = glob.glob(os.path.join(here, "runs", case, "postProcessing", "axisProfile", "*", "axis_*.xy"))
    if not fs:
        return None
    last = max(fs, key=lambda p: float(p.split(os.sep)[-2]))
    a = np.loadtxt(last)
    return a[:, 0], a[:, 3], a[:, 1], float(last.split(os.sep)[-2])   # z, pf, alpha, t
out.append("## Pore pressure along the axis (Fig. 3b: 3856 Pa/m far from the orifice, about 58010 Pa/m near it)\n")
out.append("Far: least-squares slope of pf(z) over 30 mm < z < surface - 10 mm. Near: slope through "
           "pf(0) = 0 over z < D/4 = 2.5 mm.\n")
out.append("| run | t [s] | far dpf/dz [Pa/m] | vs 3856 | near dpf/dz [Pa/m] | vs 58010 | near/far |")
out.append("|---|---|---|---|---|---|---|")
# the slopes are kept in axis.csv (runs/ is git-ignored): computed when the
# run's folder is here, read back when it is not; the figure needs the folders
AXIS = os.path.join(here, "axis.csv")
kept = {r["case"]: r for r in csv.DictReader(open(AXIS))} if os.path.exists(AXIS) else {}
cfar, missing = None, []
plt.figure(figsize=(5, 4))
for case, lab in (("row1-dx2", "3D dx 2 / 1 mm"), ("row1-dx4", "3D dx 4 / 2 mm"), ("axi-dx1", "axi dx 1 mm")):
    pr = profile(case)
    if pr is not None:
        z, pf, al, t = pr
        surf = z[al > 0.5].max() if np.any(al > 0.5) else z.max()
        far = (z > 0.03) & (z < surf - 0.01)
        kf, cf = np.polyfit(z[far], pf[far], 1)
        cfar = cf if cfar is None else cfar
        near = z < 0.0025
        kn = np.sum(z[near]*pf[near])/np.sum(z[near]**2)
        kept[case] = dict(case=case, t=repr(t), far=repr(kf), intercept=repr(cf), near=repr(kn))
        plt.plot(1e3*z, pf, label=lab)
    elif case in kept:
        missing.append(case)
        t, kf, kn = (float(kept[case][k]) for k in ("t", "far", "near"))
    else:
        continue
    out.append(f"| {lab} | {t:g} | {kf:.0f} | {100*(kf/3856-1):+.1f} % | {kn:.0f} | {100*(kn/58010-1):+.1f} % | {kn/kf:.1f} |")
with open(AXIS, "w", newline="") as fh:
    w = csv.DictWriter(fh, ["case", "t", "far", "intercept", "near"])
    w.writeheader()
    w.writerows(kept[c] for c in sorted(kept))
zz = np.linspace(0.03, 0.11, 20)
c0 = cfar if cfar is not None else 0.0
plt.plot(1e3*zz, c0 + 3856*zz, "k:", lw=1.2, label="slope 3856 Pa/m (paper, far), same intercept as the far fit")
zn = np.linspace(0, 0.01, 5)
plt.plot(1e3*zn, 58010*zn, "k--", lw=0.8, label="slope 58010 Pa/m (paper, near)")
plt.xlabel("z [mm]"); plt.ylabel("pf [Pa]"); plt.legend(fontsize=7)
plt.title("Row 1, d 538 um, 12 L/min: pf on the axis (Fig. 3b)", fontsize=9)
plt.tight_layout()
if missing:
    print("post.py: fig3b_pf_axis.png left as it is: no runs/ folder for", " ".join(missing))
else:
    plt.savefig(os.path.join(here, "fig3b_pf_axis.png"), dpi=120)
plt.close()
out.append("")

open(os.path.join(here, "tables.md"), "w").write("\n".join(out) + "\n")
print("\n".join(out))
