#!/usr/bin/python3
"""Tables of validation/formulations from results.csv (run.py): for each
formulation and point the three meshes, the observed order, the Richardson
limit and the GCI (gdf.convergence), the error of the converged Q against
the paper's model fitted to the experiments (Eq. 1 or 24 with the top open,
Eq. 23 otherwise), and the calibration of b on the open top of row 1.

    validation/formulations/post.py        -> tables.md, and the README's
                                              accuracy table (between its
                                              <!-- accuracy --> markers)
"""
import csv, glob, math, os, sys
import numpy as np
here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(here, "..", "..", "python"))
from gdf.convergence import richardson  # noqa: E402
from gdf import records  # noqa: E402
sys.path.insert(0, here)
from run import FORMULATIONS, POINTS, CALIBRATED, case_runs  # noqa: E402

TARGET = {"row1-open": "calibration", "row1-closed": "10 %",
          "row4-open": "20 %", "row5-open": "20 %"}


RHO_P = 2500.0
# Fig. 3(b) of Zhou et al. (2019): row 1, 12 L/min, 3856 z + 541.6 far,
# 58010 z near
FAR_REF, NEAR_REF, INTERCEPT_REF = 3856.0, 58010.0, 541.6
runs = os.path.join(here, "runs")
DERIVED = os.path.join(here, "derived.csv")
DKEYS = ["name", "phio", "near", "far", "intercept"]


def derived_values():
    """From each run's fields, when its folder is here (runs/ is not kept),
    stored in derived.csv and read back otherwise: the flux-weighted packing
    at the orifice phi_o = Q/(rho_p Q_region) and, on the axis (axisProfile,
    the latest sample), the near slope of p_f through p_f(0) = 0 over z in
    [0, 5] mm, the far slope and its line's p_f at z = 0 (least squares over
    30 mm < z < the free surface - 10 mm)."""
    out = ({r["name"]: r for r in csv.DictReader(open(DERIVED))}
           if os.path.exists(DERIVED) else {})
    for case in sorted(glob.glob(os.path.join(runs, "*"))):
        name = os.path.basename(case)
        row = {"name": name}
        q = records.read_steady(case)
        reg = records.read_steady(case, "orificeRegionFlux")
        if q and reg and q.get("Q") and reg.get("Q"):
            row["phio"] = q["Q"]/(RHO_P*reg["Q"])
        ts = sorted(glob.glob(os.path.join(
            case, "postProcessing/axisProfile/*/axis_*.xy")),
            key=lambda p: float(p.split(os.sep)[-2]))
        if ts:
            a = np.loadtxt(ts[-1])
            z, alpha, pf = a[:, 0], a[:, 1], a[:, 3]
            if not (alpha > 0.5).any():
                continue
            zs = z[alpha > 0.5].max()
            far = (z > 0.03) & (z < zs - 0.01)
            near = (z > 0) & (z <= 0.005)
            if far.sum() > 3 and near.sum() > 1:
                kf, b = np.polyfit(z[far], pf[far], 1)
                row.update(near=np.sum(z[near]*pf[near])/np.sum(z[near]**2),
                           far=kf, intercept=b)
        if len(row) > 1:
            out[name] = {k: (repr(float(v)) if k != "name" else v)
                         for k, v in row.items()}
    with open(DERIVED, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=DKEYS, extrasaction="ignore")
        w.writeheader()
        for k in sorted(out):
            w.writerow(out[k])
    return {k: {kk: float(v) for kk, v in r.items() if kk != "name" and v}
            for k, r in out.items()}


def rows():
    out = []
    with open(os.path.join(here, "results.csv")) as f:
        for r in csv.DictReader(f):
            r["refine"] = float(r["refine"])
            try:
                r["Q"] = float(r["Q"])
                r["ref"] = float(r["Q0Model"] if r["point"].endswith("open")
                                 else r["QModel"])
            except ValueError:
                r["Q"], r["ref"] = float("nan"), float("nan")
            out.append(r)
    return out


def protocol_refines(form, point):
    """The orifice cell sizes of the point's mesh series in the protocol
    (run.py without REFINES): the meshes a verdict is judged on."""
    saved = os.environ.pop("REFINES", None)
    try:
        return [info["refine"] for _, _, _, info, _ in
                case_runs(form, point, 0.5)]
    finally:
        if saved is not None:
            os.environ["REFINES"] = saved


# Series judged on other meshes than run.py's: row 1 in 3D on the finer
# series run with REFINES=0.71,0.5,0.35 and the 0.2 % stop (the one
# siloMeshStudy -refineOnly gives; the protocol's 2 / 1.41 / 1 mm are not
# in the asymptotic range)
SERIES = {("rate", "row1-3D-12", 0.8): [0.35, 0.5, 0.71],
          ("rate", "row1-3D-12", 0.9): [0.35, 0.5, 0.71]}
# Axi series judged on finer meshes than run.py's 1 / 0.5 / 0.25 mm: the
# rate law with the steady state free of the time step converges on
# 0.25 / 0.125 / 0.0625 mm (README, "The steady state and the time
# step"), run with REFINES=0.25,0.125,0.0625; the tutorial's mesh is
# still refine 0.25 mm, the series' coarsest
FINE_AXI = {"rate": [0.0625, 0.125, 0.25], "gasPhib": [0.0625, 0.125, 0.25]}


def on_series(r, form, point):
    hs = SERIES.get((form, point, float(r["b"]))) \
        or (FINE_AXI.get(form) if POINTS[point][2][0] == "axi" else None) \
        or protocol_refines(form, point)
    return any(abs(r["refine"] - h) < 1e-9*h for h in hs)


def series(rs, form, point, b):
    """The runs of the point's protocol series (finer meshes run with
    REFINES are tabulated apart: finer_table)."""
    s = [r for r in rs if r["form"] == form and r["point"] == point
         and abs(float(r["b"]) - b) < 1e-9 and on_series(r, form, point)]
    return sorted(s, key=lambda r: r["refine"])


def finer_table(rs):
    """Runs on meshes beyond a point's series (REFINES), each beside its
    series: the protocol's verdict is not judged on them."""
    extra = [r for r in rs if r["point"] in POINTS and r["form"] in
             FORMULATIONS and not on_series(r, r["form"], r["point"])]
    if not extra:
        return []
    out = ["## Off the series: other meshes (REFINES)", "",
           "Runs on orifice cells other than a point's series (finer ones, "
           "mostly), next to the series' values (fine / medium / coarse); "
           "the verdicts above are judged on the series only. See the "
           "README, \"Below a quarter grain\".", "",
           "| formulation | point | b | series | other meshes (refine: Q "
           "against the model) |", "| --- | --- | --- | --- | --- |"]
    keys = sorted({(r["form"], r["point"], float(r["b"])) for r in extra})
    for form, point, b in keys:
        ser = series(rs, form, point, b)
        fin = sorted((r for r in extra if (r["form"], r["point"],
                                           float(r["b"])) == (form, point, b)),
                     key=lambda r: r["refine"])
        out.append("| %s | %s | %g | %s | %s |" % (
            form, point, b, " / ".join(pct(r["Q"], r["ref"]) for r in ser),
            ", ".join("%g mm: %s%s" % (r["refine"], pct(r["Q"], r["ref"]),
                                        "" if r["found"] == "yes"
                                        else " (not steady)")
                      for r in fin)))
    return out + [""]


def judge(s):
    """(fine, limit, p, gci, verdict) of a series of three meshes, Q in
    kg/s; limit nan when not converged by order."""
    ok = [r for r in s if r["rc"] == "0" and not math.isnan(r["Q"])]
    if len(ok) < 3:
        return None
    h = [r["refine"] for r in ok[:3]]
    f = [r["Q"] for r in ok[:3]]
    res = richardson(h, f)
    two = abs(f[0] - f[1])/abs(f[0])
    if not math.isnan(res["fExt"]):
        verdict = "order %.2f" % res["p"]
        lim = res["fExt"]
    elif two < 0.02:
        verdict = "two finest within %.1f %%" % (100*two)
        lim = f[0]
    else:
        verdict = "not converged: " + res["note"]
        lim = float("nan")
    steady = "/".join("y" if r["found"] == "yes" else "n" for r in ok[:3])
    return dict(fine=f[0], limit=lim, p=res["p"], gci=res["gciFine"],
                verdict=verdict, values=f, h=h, steady=steady, two=two)


def pct(x, ref):
    return "" if math.isnan(x) else "%+.1f %%" % (100*(x/ref - 1))


LABELS = {
    "row1-open": "row 1 axi, open top, no air (the calibration)",
    "row1-closed": "row 1 axi, closed top, no air",
    "row1-6": "row 1 axi, 6 L/min",
    "row1-12": "row 1 axi, 12 L/min (the main job)",
    "row1-24": "row 1 axi, 24 L/min",
    "row1-36": "row 1 axi, 36 L/min",
    "row1-d190-12": "row 1 axi, d 190 um, 12 L/min",
    "row1-d1129-12": "row 1 axi, d 1129 um, 12 L/min",
    "bev-D15-open": "Beverloo, D 15 mm, open top",
    "bev-D20-open": "Beverloo, D 20 mm, open top",
    "row1-3D-12": "row 1 in 3D, 12 L/min",
    "row2-12": "row 2 (cylinder, lateral disk), 12 L/min",
    "row3-12": "row 3 (cylinder, lateral slot), 12 L/min",
    "row4-12": "row 4 (box, bottom slot), 12 L/min",
    "row5-12": "row 5 (box, lateral slot), 12 L/min",
    "row4-2": "row 4, 2 L/min (the tutorial's)",
    "row5-2": "row 5, 2 L/min (the tutorial's)",
    "row4-open": "row 4, open top",
    "row5-open": "row 5, open top",
}


def readme_block(rs, form="rate"):
    """The README's accuracy table: the default formulation's converged Q
    first, then its tutorial's default mesh (axi: dx 2 / refine 0.25 mm,
    the coarsest of the three; 3D: the tutorials' dx/refine),
    from the same results.csv as tables.md."""
    b = CALIBRATED[form]
    out = ["Against Eq. (23) (Eq. 1 or 24 for an open top) with Table I's "
           "parameters, which are fitted to the experiments. The default "
           "formulation (rateDilatancy, PailhaPouliquen b %g, Macdonald's "
           "constants); b calibrated once, on the converged open top of "
           "row 1 (d 538 um, no air); every other row is a prediction. "
           "Converged: three meshes refined at the orifice, the observed "
           "order and its Richardson limit, or the two finest within 2 %%; "
           "the axi series are refine 0.25 / 0.125 / 0.0625 mm (the "
           "tutorial's mesh is the coarsest), the 3D cylinder's 0.71 / "
           "0.5 / 0.35 mm, the other 3D silos' the tutorials' meshes "
           "refined twice. Every Q is at its steady stop (0.5 %%; 0.2 %% "
           "for row 1 in 3D) and converged in the time step: the steady "
           "state does not depend on maxCo at or below 0.2 "
           "(validation/formulations/README.md, \"The steady state and the "
           "time step\"). "
           "Generated by `validation/formulations/post.py`; every "
           "formulation's table: "
           "[validation/formulations/tables.md](validation/formulations/"
           "tables.md)." % b, "",
           "| point | converged | how | default mesh | target |",
           "| --- | --- | --- | --- | --- |"]
    for point in POINTS:
        s = series(rs, form, point, b if point != "row1-open" else b)
        j = judge(s) if s else None
        if not j:
            continue
        ref = s[0]["ref"]
        lim = pct(j["limit"], ref)
        met = ""
        tgt = TARGET.get(point, "10 %")
        if lim and tgt.endswith("%"):
            met = " (met)" if abs(j["limit"]/ref - 1) <= float(tgt[:-2])/100 \
                else " (**missed**)"
        # the tutorial's own mesh: axi the finest of the protocol's series,
        # 3D its coarsest (the tutorials' dx/refine)
        hs = protocol_refines(form, point)
        h0 = POINTS[point][2][2][0] if POINTS[point][2][0] == "axi" \
            else max(hs)
        default = ([r for r in rs if r["form"] == form and r["point"] == point
                    and abs(float(r["b"]) - b) < 1e-9
                    and abs(r["refine"] - h0) < 1e-9*h0] or [s[0]])[0]
        how = j["verdict"].replace("not converged: ", "") + ("" if math.isnan(j["gci"])
                              else ", GCI %.1f %%" % (100*j["gci"]))
        out.append("| %s | %s | %s | %s (dx/refine %g/%g mm) | %s%s |" % (
            LABELS.get(point, point), lim or "not converged", how,
            pct(default["Q"], ref), float(default["dx"]), default["refine"],
            tgt, met))
    s12 = series(rs, form, "row1-12", b)
    d = dv.get(s12[0]["name"], {}) if s12 and s12[0]["rc"] == "0" else {}
    if d:
        out += ["", "Fig. 3(b), row 1 at 12 L/min on the finest mesh (refine "
                "%g mm; the medium mesh is within 4 %%): the near-orifice "
                "gradient (z in [0, 5] mm) %+.0f %% of 58 010 Pa/m (target "
                "20 %%), the far gradient %+.0f %% of 3856 Pa/m (not "
                "independent: it chose Macdonald's constants), the orifice "
                "region's extra drop (the far line's intercept) %+.0f %% of "
                "541.6 Pa (target 15 %%); the packing at the orifice %.3f "
                "(Eq. 2: 0.41)." % (
                    s12[0]["refine"], 100*(d["near"]/NEAR_REF - 1),
                    100*(d["far"]/FAR_REF - 1),
                    100*(d["intercept"]/INTERCEPT_REF - 1), d["phio"])]
    return out


def write_readme(block):
    path = os.path.join(here, "..", "..", "README.md")
    txt = open(path).read()
    a, z = "<!-- accuracy -->\n", "<!-- /accuracy -->"
    i, k = txt.find(a), txt.find(z)
    if i < 0 or k < i:
        sys.exit("post.py: no <!-- accuracy --> block in README.md")
    open(path, "w").write(txt[:i + len(a)] + "\n".join(block) + "\n"
                          + txt[k:])


def cost_table(rs):
    """CPU per step and per run of each formulation against the rate law
    on the same point, mesh and b (pairs where both ran to the end), and
    how many of each formulation's runs failed (the stability guard or a
    solver's fatal error)."""
    # the axi tutorial ran at maxCo 0.2 when the rate series was made: a
    # run with EXTRA "-maxCo 0.2" is on the same settings
    key = lambda r: (r["point"], r["refine"], r["b"],  # noqa: E731
                     r["extra"].replace("-maxCo 0.2", "").strip())
    rate = {key(r): r for r in rs if r["form"] == "rate" and r["rc"] == "0"}
    out = ["## Cost and stability against the rate law", "",
           "Each formulation's runs paired with the rate law's on the same "
           "point, mesh, b and options (both ended normally): the geometric "
           "mean of the solver's CPU per step and per run; runs that failed "
           "(rc not 0: the stability guard's stop or a fatal error) out of "
           "those run.", "",
           "| formulation | pairs | CPU per step | CPU per run | failed runs |",
           "| --- | --- | --- | --- | --- |"]
    for form in FORMULATIONS:
        mine = [r for r in rs if r["form"] == form]
        if not mine:
            continue
        bad = sum(r["rc"] != "0" for r in mine)
        ps, pr = [], []
        for r in mine:
            q = rate.get(key(r))
            if form == "rate" or q is None or r["rc"] != "0":
                continue
            try:
                c, n = float(r["cpu"]), float(r["steps"])
                c0, n0 = float(q["cpu"]), float(q["steps"])
            except (ValueError, KeyError):
                continue
            if c > 0 and c0 > 0 and n > 0 and n0 > 0:
                ps.append(math.log((c/n)/(c0/n0)))
                pr.append(math.log(c/c0))
        g = lambda v: "%.2f" % math.exp(sum(v)/len(v)) if v else "-"  # noqa
        out.append("| %s | %d | %s | %s | %d of %d |" % (
            form, len(ps), "1" if form == "rate" else g(ps),
            "1" if form == "rate" else g(pr), bad, len(mine)))
    return out + [""]


def stability_tables():
    """stability.py's rows: the cost in one session, and the maxCo map."""
    path = os.path.join(here, "stability.csv")
    if not os.path.exists(path):
        return []
    st = list(csv.DictReader(open(path)))
    out = []
    cost = [r for r in st if r["kind"] == "cost" and r["rc"] == "0"]
    if cost:
        out += ["## Cost in one session (stability.py cost)", "",
                "Row 1 at 12 L/min, dx 2 / refine 0.5 mm, maxCo 0.2, each "
                "formulation at its calibrated b, all of them in turn in each "
                "round on the idle machine; the ratios are to rate's run of "
                "the same round, their median over the rounds.", "",
                "| formulation | b | rounds | steps | CPU per step [ms] | per "
                "step / rate | CPU per run [s] | per run / rate |",
                "| --- | --- | --- | --- | --- | --- | --- | --- |"]
        base = {r["round"]: r for r in cost if r["form"] == "rate"}
        for form in FORMULATIONS:
            mine = [r for r in cost if r["form"] == form and r["round"] in base]
            if not mine:
                continue
            med = lambda v: sorted(v)[len(v)//2]  # noqa: E731
            ps = med([float(r["cpuPerStep"])/float(base[r["round"]]["cpuPerStep"])
                      for r in mine])
            pr = med([float(r["cpu"])/float(base[r["round"]]["cpu"])
                      for r in mine])
            out.append("| %s | %s | %d | %s | %.2f | %.2f | %.2f | %.2f |" % (
                form, mine[0]["b"], len(mine),
                "/".join(sorted({r["steps"] for r in mine})),
                1e3*med([float(r["cpuPerStep"]) for r in mine]), ps,
                med([float(r["cpu"]) for r in mine]), pr))
        out.append("")
    mp = [r for r in st if r["kind"] == "map"]
    if mp:
        cos = sorted({float(r["maxCo"]) for r in mp})
        out += ["## Stability map: the Courant limit (stability.py map)", "",
                "Row 1 at 12 L/min, dx 2 / refine 0.5 mm, each formulation at "
                "its calibrated b: how each run ended, with its Q against "
                "Eq. 23 and its steps.", "",
                "| formulation | " + " | ".join("maxCo %g" % c for c in cos)
                + " |", "| --- |" + " --- |"*len(cos)]
        for form in FORMULATIONS:
            cells = []
            for c in cos:
                r = next((x for x in mp if x["form"] == form
                          and float(x["maxCo"]) == c), None)
                if r is None:
                    cells.append("")
                elif r["rc"] == "0":
                    cells.append("%s, %+.1f %%, %s steps" % (
                        r["stop"], 100*float(r["QModelDiff"]), r["steps"]))
                else:
                    cells.append("**%s** (%s steps)" % (r["stop"], r["steps"]))
            if any(cells):
                out.append("| %s | %s |" % (form, " | ".join(cells)))
        out.append("")
    return out


def main():
    global dv
    dv = derived_values()
    rs = rows()
    out = ["# Formulations against the experiments, mesh-converged",
           "", "Generated by post.py from results.csv (run.py). Q against the "
           "paper's model fitted to the experiments: Eq. (1)/(24) with the top "
           "open, Eq. (23) otherwise. Three meshes refined at the orifice "
           "(refine fine/medium/coarse in mm; axi: blockMesh dx 2 mm; 3D "
           "cylinders dx 4, boxes dx 3); 'converged' is an observed order "
           "with its Richardson limit, or the two finest within 2 %.", ""]
    forms = [f for f in FORMULATIONS if any(r["form"] == f for r in rs)]
    for form in forms:
        out += ["## %s: %s" % (form, FORMULATIONS[form][0]), ""]
        # calibration
        cal = sorted({float(r["b"]) for r in rs if r["form"] == form
                      and r["point"] == "row1-open"})
        pts = []
        if cal:
            out += ["Calibration on row 1, open top, no air:", "",
                    "| b | meshes (fine / medium / coarse) | converged | "
                    "against Eq. 1 |", "| --- | --- | --- | --- |"]
            for b in cal:
                j = judge(series(rs, form, "row1-open", b))
                if not j:
                    continue
                ref = series(rs, form, "row1-open", b)[0]["ref"]
                out.append("| %g | %s | %s (%s) | %s |" % (
                    b, " / ".join(pct(v, ref) for v in j["values"]),
                    "%.2f g/s" % (1e3*j["limit"]) if not math.isnan(j["limit"])
                    else "-", j["verdict"], pct(j["limit"], ref)))
                if not math.isnan(j["limit"]):
                    pts.append((b, j["limit"]/ref - 1))
            out.append("")
            if len(pts) >= 2:
                pts.sort()
                bc = None
                for (b0, e0), (b1, e1) in zip(pts, pts[1:]):
                    if e0*e1 <= 0 and e0 != e1:
                        bc = b0 + (b1 - b0)*e0/(e0 - e1)
                out.append("Calibrated b (converged open top = Eq. 1): %s"
                           % ("%.3f" % bc if bc else "outside the range run"))
                out.append("")
        bs = sorted({float(r["b"]) for r in rs if r["form"] == form
                     and r["point"] != "row1-open"})
        for b in bs:
            out += ["Predictions with b %g:" % b, "",
                    "| point | meshes (fine / medium / coarse) | converged | "
                    "GCI | verdict | steady | target |",
                    "| --- | --- | --- | --- | --- | --- | --- |"]
            for point in POINTS:
                s = series(rs, form, point, b)
                if not s:
                    continue
                j = judge(s)
                ref = next((r["ref"] for r in s if not math.isnan(r["ref"])),
                           float("nan"))
                if not j:
                    out.append("| %s | %s | - | - | incomplete (%s) | | %s |" % (
                        point, " / ".join(pct(r["Q"], ref) for r in s),
                        ", ".join("rc %s" % r["rc"] for r in s),
                        TARGET.get(point, "10 %")))
                    continue
                out.append("| %s | %s | %s | %s | %s | %s | %s |" % (
                    point, " / ".join(pct(v, ref) for v in j["values"]),
                    pct(j["limit"], ref),
                    "" if math.isnan(j["gci"]) else "%.1f %%" % (100*j["gci"]),
                    j["verdict"], j["steady"], TARGET.get(point, "10 %")))
            out.append("")
            # Fig. 3(b) and phi_o on row 1 at 12 L/min
            s12 = series(rs, form, "row1-12", b)
            if s12 and any(r["name"] in dv for r in s12):
                out += ["Row 1 at 12 L/min, the pore pressure on the axis "
                        "(Fig. 3b: near 58010 Pa/m over z in [0, 5] mm, far "
                        "3856 Pa/m, the far line's intercept 541.6 Pa) and "
                        "the flux-weighted packing at the orifice (Eq. 2: "
                        "0.41):", "",
                        "| mesh (refine) | near slope | far slope | "
                        "intercept | phi_o |", "| --- | --- | --- | --- | --- |"]
                for r in s12:
                    # a run that failed leaves the fields it blew up with
                    d = dv.get(r["name"], {}) if r["rc"] == "0" else {}
                    f = lambda k, ref: ("%.0f (%+.1f %%)" % (d[k], 100*(d[k]/ref - 1))  # noqa: E731
                                        if k in d else "-")
                    out.append("| %g mm | %s | %s | %s | %s |" % (
                        r["refine"], f("near", NEAR_REF), f("far", FAR_REF),
                        f("intercept", INTERCEPT_REF),
                        "%.3f" % d["phio"] if "phio" in d else "-"))
                out.append("")
    out += finer_table(rs)
    out += cost_table(rs)
    out += stability_tables()
    open(os.path.join(here, "tables.md"), "w").write("\n".join(out) + "\n")
    print("\n".join(out))
    write_readme(readme_block(rs))


if __name__ == "__main__":
    main()
