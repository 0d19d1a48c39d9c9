#!/usr/bin/python3
"""Post-processing of run.py: Q* table + Eq. (23) (CSV, Fig. 4b-like PNG) and
the centre-line pore-pressure profile at Q_air* = 0.5 (Fig. 5b-like PNG).
usage: post.py [--res 32] [--profile-res 32,64]"""
import argparse, glob, math, os, re, sys
import numpy as np
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(here, "..", "..", "tests", "lib"))
from foamfields import read_internal  # noqa: E402
sys.path.insert(0, os.path.join(here, "..", "..", "python"))
from gdf import records  # noqa: E402
import run as R  # noqa: E402

rho, g, L, D, sgL3, thick = R.rho, R.g, R.L, R.D, R.sgL3, R.thick
Qscale = rho*sgL3            # kg/s per metre of thickness


def steady(case):
    return records.read_steady(case)


def eq23(Qair_s, Q0_s, A, zeta=1.0):
    """2D Eq. (23), N_i = 0, phi_o rho_p = rho, S0 = D per unit thickness."""
    Nv = A*Q0_s*L/(zeta*D)
    Qt = np.asarray(Qair_s)/Q0_s
    Qb = (-Nv + np.sqrt(Nv**2 + 4*(1 + Nv*Qt)))/2
    return Qb*Q0_s


def table(res):
    rows = []
    for name in ["none", "0", "0.25", "0.5", "0.75", "1.0", "1.5"]:
        case = os.path.join(here, "runs", "r%d_%s" % (res, name))
        s = steady(case)
        if not s or s.get("found") != "yes":
            continue
        rows.append((name, s))
    return rows


def profile(res, qname="0.5"):
    case = os.path.join(here, "runs", "r%d_%s" % (res, qname))
    s = steady(case)
    C = read_internal(os.path.join(case, "0", "C"))
    x, z = C[:, 0], C[:, 2]
    dx = L/res
    centre = np.abs(x) < 0.51*dx             # the two columns beside x = 0
    times = sorted((float(t) for t in os.listdir(case)
                    if re.match(r"^[0-9.e-]+$", t) and float(t) > 0
                    and os.path.exists(os.path.join(case, t, "pf"))))
    ts = [t for t in times if s["tStart"] <= t <= s["tEnd"]]
    prof, zsurf = [], []
    for t in ts:
        tn = "%g" % t
        pf = read_internal(os.path.join(case, tn, "pf"))
        a = read_internal(os.path.join(case, tn, "alpha.grains"))
        zc = np.unique(np.round(z[centre], 9))
        pc = np.array([pf[centre & (np.abs(z - zz) < 1e-9)].mean() for zz in zc])
        ac = np.array([a[centre & (np.abs(z - zz) < 1e-9)].mean() for zz in zc])
        prof.append(pc)
        zsurf.append(zc[ac > 0.5].max() if (ac > 0.5).any() else 0)
    P = np.mean(prof, axis=0)/(rho*g*L)
    Z = zc/L
    return Z, P, np.array(ts), min(zsurf)/L, s


def orificeA(res, name):
    """Fig. 6(b): plateau-mean dpf/dz (units rho g) at the orifice (first cell
    row over it, pf(0) = 0) and over the half disk r < D/2 above it, divided
    by the Eq. (20) value eta_f v_rel/kappa_v = (Qair* - Q*) L/(zeta D)."""
    case = os.path.join(here, "runs", "r%d_%s" % (res, name))
    s = steady(case)
    C = read_internal(os.path.join(case, "0", "C"))
    xs, zs = np.unique(np.round(C[:, 0], 9)), np.unique(np.round(C[:, 2], 9))
    ix = np.searchsorted(xs, np.round(C[:, 0], 9)); iz = np.searchsorted(zs, np.round(C[:, 2], 9))
    times = sorted(float(t) for t in os.listdir(case)
                   if re.match(r"^[0-9.e-]+$", t) and float(t) > 0
                   and os.path.exists(os.path.join(case, t, "pf")))
    ts = [t for t in times if s["tStart"] <= t <= s["tEnd"]]
    go, gz = [], []
    X, Zg = np.meshgrid(xs, zs, indexing="ij")
    onOr = np.abs(xs) < D/2
    zone = np.hypot(X, Zg) < D/2
    for t in ts:
        pf = read_internal(os.path.join(case, "%g" % t, "pf"))
        F = np.zeros((len(xs), len(zs))); F[ix, iz] = pf
        go.append(np.mean(F[onOr, 0]/zs[0]))
        G = np.gradient(F, zs, axis=1)
        gz.append(np.mean(G[zone]))
    Qs = s["Q"]/Qscale
    ref = (float(name) - Qs)*L/(R.zeta*D)*rho*g
    return np.mean(go)/ref, np.mean(gz)/ref, len(ts)


def fits(Z, P, zsurf_min):
    Dl = D/L
    near = Z <= 0.25*Dl + 1e-12              # cells within D/4 of the floor
    if near.sum() < 2:
        near = np.argsort(Z)[:2]
    kn = np.sum(Z[near]*P[near])/np.sum(Z[near]**2)   # through pf(0) = 0
    far = (Z >= 1.0) & (Z <= zsurf_min - 0.25)
    kf, cf = np.polyfit(Z[far], P[far], 1)
    ztr = cf/(kn - kf)
    return kn, kf, cf, ztr, near, far


def write_table(res):
    rows = table(res)
    d = dict(rows)
    if "none" not in d:
        return None, None
    Q0s = d["none"]["Q"]/Qscale
    lines = ["case,gasModel,Qair_star,Qair_m3s_1mm,tStart,tEnd,Q_kgs_per_m,Q_star,"
             "QHalvesDiff,QStd_rel,Qeq23_A1,Qeq23_A068,reldiff_A068,reldiff_A1"]
    pts = []
    for name, s in rows:
        Qs = s["Q"]/Qscale
        qa = 0.0 if name == "none" else float(name)
        if name == "none":
            e1 = e68 = Q0s
        else:
            e1 = float(eq23(qa, Q0s, 1.0)); e68 = float(eq23(qa, Q0s, 0.68))
        lines.append("%s,%s,%g,%.6g,%.4f,%.4f,%.5f,%.5f,%.4f,%.4f,%.5f,%.5f,%.4f,%.4f" % (
            name, "none" if name == "none" else "Darcy", qa, qa*sgL3*thick,
            s["tStart"], s["tEnd"], s["Q"], Qs, s["QHalvesDiff"], s["QStd"]/s["QMean"],
            e1, e68, Qs/e68 - 1, Qs/e1 - 1))
        if name != "none":
            pts.append((qa, Qs))
    lines[0] += ",A_orifice,A_zoneD2"
    for i, (name, s_) in enumerate(rows):
        if name == "none":
            lines[i + 1] += ",,"
            continue
        try:
            Ao, Az, n = orificeA(res, name)
            lines[i + 1] += ",%.3f,%.3f" % (Ao, Az)
        except Exception as e:  # noqa
            lines[i + 1] += ",,"
    csv = os.path.join(here, "results_r%d.csv" % res)
    open(csv, "w").write("\n".join(lines) + "\n")
    print("\n".join(lines))

    return Q0s, pts


if __name__ == "__main__":
    ap = argparse.ArgumentParser()
    ap.add_argument("--res", type=int, default=32)
    ap.add_argument("--profile-res", default="32,64")
    a = ap.parse_args()
    Q0s, pts = write_table(a.res)
    if Q0s is None:
        sys.exit("no uncoupled case")
    if a.res != 64:
        write_table(64)          # the 64-cell runs, if their uncoupled case is there
    # Fig. 4(b)-like
    qa = np.linspace(0, 1.1*max(p[0] for p in pts), 200)
    plt.figure(figsize=(5, 4))
    plt.plot(qa, eq23(qa, Q0s, 1.0), "k--", label="Eq. (23), A = 1")
    plt.plot(qa, eq23(qa, Q0s, 0.68), "r-", label="Eq. (23), A = 0.68")
    plt.plot([p[0] for p in pts], [p[1] for p in pts], "bs",
             label="granularDarcyFoam, %d cells/L" % a.res)
    plt.axhline(Q0s, color="g", ls=":", label="uncoupled (open top) Q0*")
    for r in (64,):
        p64 = [(float(n), s_["Q"]/Qscale) for n, s_ in table(r) if n != "none"]
        if p64 and r != a.res:
            plt.plot([p[0] for p in p64], [p[1] for p in p64], "m^", ms=8,
                     label="%d cells/L" % r)
        s = steady(os.path.join(here, "runs", "r%d_none" % r))
        if s and s.get("found") == "yes" and r != a.res:
            plt.plot([0.0], [s["Q"]/Qscale], "mv", ms=8, label="%d cells/L uncoupled" % r)
    plt.xlabel(r"$Q_{air}/\sqrt{gL^3}$"); plt.ylabel(r"$Q/\rho\sqrt{gL^3}$")
    plt.legend(fontsize=8); plt.grid(alpha=.3); plt.tight_layout()
    plt.savefig(os.path.join(here, "fig4b_Q_vs_Qair.png"), dpi=130)

    # Fig. 5(b)-like
    plt.figure(figsize=(5, 4))
    plines = ["res,Qair_star,Q_star,n_times,t0,t1,near_slope,far_slope,far_intercept,"
              "ratio,z_transition_over_D,Darcy_far_slope_(Qair*-Q*)/zeta,"
              "orifice_mean_slope,ratio_orifice_mean,z_transition_orifice_mean_over_D,"
              "Eq20_slope_4(Qair*-Q*)"]
    for r in [int(x) for x in a.profile_res.split(",")]:
        case = os.path.join(here, "runs", "r%d_0.5" % r)
        s = steady(case)
        if not s or s.get("found") != "yes":
            continue
        Z, P, ts, zs, s = profile(r)
        kn, kf, cf, ztr, near, far = fits(Z, P, zs)
        Qs = s["Q"]/Qscale
        np.savetxt(os.path.join(here, "profile_r%d_Qair0.5.csv" % r),
                   np.c_[Z, P], delimiter=",", header="z_over_L,pf_over_rhogL",
                   comments="")
        Ao, Az, n = orificeA(r, "0.5")
        k20 = (0.5 - Qs)*L/(R.zeta*D)
        ko = Ao*k20                 # orifice-mean dpf/dz, units rho g
        zo = cf/(ko - kf)
        plines.append("%d,0.5,%.5f,%d,%.3f,%.3f,%.4f,%.4f,%.4f,%.3f,%.3f,%.4f,%.4f,%.3f,%.3f,%.4f" % (
            r, Qs, len(ts), ts[0], ts[-1], kn, kf, cf, kn/kf, ztr*L/D, 0.5 - Qs,
            ko, ko/kf, zo*L/D, k20))
        plt.plot(Z, P, "o" if r == 32 else ".", ms=3, label="%d cells/L" % r)
        zz = np.linspace(0, Z.max(), 50)
        plt.plot(zz[zz < 0.3], kn*zz[zz < 0.3], "k--", lw=1,
                 label="centre-line near fit %.3f z (%d)" % (kn, r))
        if r == 32:
            plt.plot(zz[zz < 0.3], ko*zz[zz < 0.3], "g:", lw=1.5,
                     label="orifice-mean gradient %.3f z" % ko)
        plt.plot(zz, kf*zz + cf, "r-.", lw=1,
                 label="far fit %.3f z + %.3f (%d)" % (kf, cf, r))
    plt.xlabel("z / L"); plt.ylabel(r"$p^f/\rho g L$ (centre line, plateau mean)")
    plt.legend(fontsize=7); plt.grid(alpha=.3); plt.tight_layout()
    plt.savefig(os.path.join(here, "fig5b_pf_profile.png"), dpi=130)
    open(os.path.join(here, "profile_fits.csv"), "w").write("\n".join(plines) + "\n")
    print("\n".join(plines))
