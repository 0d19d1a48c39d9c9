"""gdf.fit: fit the analytical model's parameters (Eq. 23 of Zhou et al.
2019: C0, alpha_D, beta, xi_phi for bottom orifices; C0l, alpha_W, gamma_2,
lambda for lateral ones; A) to measured flow rates, with uncertainties
(bin/siloFit).

Data: a CSV with a header naming the columns D, d, Qair, Q (SI: m, m,
m3/s, kg/s) and optionally W (slot width, m) and sigma (the uncertainty of
Q, kg/s).  Without sigma every point gets the same relative weight and the
covariance is scaled by the reduced chi^2 (the scatter of the data sets the
uncertainty).  The fit is scipy's least_squares (trust region, bounds) on
the residuals (Q_model - Q)/sigma; the covariance is s^2 (J^T J)^-1.
"""
import csv
import math
import sys

import numpy as np

from . import analytical, cli

# user-facing names (siloFlowRate's and siloFlowModel's keywords) ->
# gdf.analytical's preset keys; A is a keyword of the model itself
NAMES = {"C0": "C", "C0l": "C", "alphaD": "aD", "beta": "beta",
         "xiPhi": "xi", "alphaW": "aW", "gamma2": "g2", "lambda": "lam",
         "A": "A"}
BOUNDS = {"C0": (1e-3, 10), "C0l": (1e-3, 10), "alphaD": (0, 1),
          "beta": (1e-4, 5), "xiPhi": (0.05, 2), "alphaW": (0, 1),
          "gamma2": (0, 50), "lambda": (1e-3, 5), "A": (1e-3, 10)}


def default_fit(silo):
    p = analytical.PRESETS[silo]
    if not p["lat"]:
        return ["C0", "alphaD", "beta", "xiPhi"]
    if p["disk"]:
        return ["C0l", "alphaD", "beta", "lambda"]
    return ["C0l", "alphaW", "gamma2", "lambda"]


def read_csv(path):
    with open(path) as f:
        rows = list(csv.DictReader(f))
    if not rows:
        raise ValueError("%s: no data rows" % path)
    need = ("D", "d", "Qair", "Q")
    miss = [k for k in need if k not in rows[0]]
    if miss:
        raise ValueError("%s: missing column(s) %s (need D, d, Qair, Q; "
                         "optional W, sigma)" % (path, ", ".join(miss)))
    out = {k: np.array([float(r[k]) for r in rows])
           for k in rows[0] if k in need + ("W", "sigma")}
    return out


def preset_value(silo, name):
    p = analytical.PRESETS[silo]
    return 1.0 if name == "A" else p[NAMES[name]]


def predict(silo, values, data, phib=0.6, rhop=2500.0, darcy=False):
    """Q_model at every data point for the parameter values (dict)."""
    params = {NAMES[k]: v for k, v in values.items() if k != "A"}
    A = values.get("A", 1.0)
    W = data.get("W")
    return np.array([analytical.model(
        silo, data["Qair"][i], d=data["d"][i], phib=phib, A=A, darcy=darcy,
        D=data["D"][i], W=None if W is None else W[i], rhop=rhop,
        params=params)["Q"] for i in range(len(data["Q"]))])


def fit(silo, data, names=None, phib=0.6, rhop=2500.0, darcy=False):
    """Least-squares fit; returns dict with values, sigmas, covariance,
    the residuals and chi2 information."""
    from scipy.optimize import least_squares
    names = names or default_fit(silo)
    for n in names:
        if n not in NAMES:
            raise ValueError("unknown parameter %s; valid: %s"
                             % (n, ", ".join(NAMES)))
    lateral = analytical.PRESETS[silo]["lat"]
    if ("C0" in names and lateral) or ("C0l" in names and not lateral):
        raise ValueError("%s is a %s orifice: fit %s" % (
            silo, "lateral" if lateral else "bottom",
            "C0l" if lateral else "C0"))
    Q = data["Q"]
    sig = data.get("sigma")
    weighted = sig is not None
    if not weighted:
        sig = np.abs(Q)
    x0 = np.array([preset_value(silo, n) for n in names], float)
    lo = np.array([BOUNDS[n][0] for n in names])
    hi = np.array([BOUNDS[n][1] for n in names])
    x0 = np.clip(np.where(x0 > lo, x0, 0.5 * (lo + hi)), lo, hi)

    def res(x):
        return (predict(silo, dict(zip(names, x)), data, phib, rhop, darcy)
                - Q) / sig
    r = least_squares(res, x0, bounds=(lo, hi), x_scale="jac")
    n, p = len(Q), len(names)
    chi2 = float(np.sum(r.fun ** 2))
    J = r.jac
    try:
        cov = np.linalg.inv(J.T @ J)
    except np.linalg.LinAlgError:
        cov = np.full((p, p), np.nan)
    s2 = chi2 / (n - p) if n > p else float("nan")
    if not weighted:
        cov = cov * s2
    return dict(names=names, values=dict(zip(names, r.x)),
                sigmas=dict(zip(names, np.sqrt(np.abs(np.diag(cov))))),
                cov=cov, chi2=chi2, dof=n - p, n=n, success=r.success,
                relres=(r.fun * sig) / Q, weighted=weighted)


def preset_text(silo, res, source):
    out = ["// siloFit: Eq. 23 parameters fitted to %s (%d points, %d "
           "parameters)" % (source, res["n"], len(res["names"])),
           "// the others are those of the Table I preset; use with",
           "//   siloCase ... -analytical THIS_FILE",
           "silo        %s;" % silo]
    for k in res["names"]:
        out.append("%-11s %.6g;  // +- %.2g (1 sigma)"
                   % (k, res["values"][k], res["sigmas"][k]))
    return "\n".join(out) + "\n"


def options(silo, res):
    """The same parameters as siloFlowRate options."""
    return "-silo %s " % silo + " ".join(
        "-%s %.6g" % (k, res["values"][k]) for k in res["names"])


USAGE = """\
Usage: siloFit -silo PRESET DATA.csv [-fit P1,P2,...] [-phib 0.6]
               [-rhoP 2500] [-darcy] [-o PRESETFILE]

Fits the analytical model (Eq. 23) to measured flow rates.  DATA.csv has a
header with the columns D, d, Qair, Q (m, m, m3/s, kg/s) and optionally W
(slot width, m) and sigma (uncertainty of Q, kg/s).  -silo names the Table I
preset whose formula (orifice position and shape) and other parameters are
used.  Parameters: C0 alphaD beta xiPhi (bottom), C0l alphaW gamma2 lambda
(lateral), A; default: C0 alphaD beta xiPhi (bottom), C0l alphaW gamma2
lambda (lateral slot), C0l alphaD beta lambda (lateral disk).
Prints each value with its 1-sigma uncertainty and the siloFlowRate options;
-o writes an OpenFOAM preset for `siloCase -analytical FILE`.
"""


def main(argv=None):
    argv = sys.argv[1:] if argv is None else argv
    opts = {"silo": (str, None), "fit": (str, None), "phib": (float, 0.6),
            "rhoP": (float, 2500.0), "o": (str, None)}
    try:
        a, files = cli.parse(argv, opts, ("darcy",), USAGE, positional=True)
    except cli.UsageError as err:
        sys.stderr.write("siloFit: %s\n" % err)
        return 2
    if a["silo"] not in analytical.PRESETS or len(files) != 1:
        sys.stderr.write("siloFit: need -silo PRESET (%s) and one CSV file "
                         "(see -help)\n" % " | ".join(analytical.PRESETS))
        return 2
    try:
        data = read_csv(files[0])
        res = fit(a["silo"], data, a["fit"].split(",") if a["fit"] else None,
                  float(a["phib"]), float(a["rhoP"]), a["darcy"])
    except ValueError as err:
        sys.stderr.write("siloFit: %s\n" % err)
        return 2
    print("siloFit: %s, %d points, %s, chi2/dof %.3g%s"
          % (a["silo"], res["n"], "weights 1/sigma" if res["weighted"]
             else "equal relative weights (sigma from the scatter)",
             res["chi2"] / max(res["dof"], 1),
             "" if res["success"] else " (least_squares did not converge)"))
    print("  %-8s %12s %12s %12s" % ("param", "fit", "+- 1 sigma",
                                     "Table I"))
    for k in res["names"]:
        print("  %-8s %12.5g %12.3g %12.5g" % (
            k, res["values"][k], res["sigmas"][k],
            preset_value(a["silo"], k)))
    rr = res["relres"]
    print("  relative residuals: rms %.3g %%, max %.3g %%"
          % (100 * math.sqrt(np.mean(rr ** 2)), 100 * np.abs(rr).max()))
    print("  siloFlowRate %s" % options(a["silo"], res))
    if a["o"]:
        with open(a["o"], "w") as f:
            f.write(preset_text(a["silo"], res, files[0]))
        print("  wrote %s (siloCase -analytical %s)" % (a["o"], a["o"]))
    return 0
