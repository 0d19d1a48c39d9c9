"""gdf.siloCase: a complete, runnable granularDarcyFoam case for any silo
that gdf.mesh (siloMesh) can build, in one command (bin/siloCase).

Every value a dictionary needs (geometry, material, gas, and the derived
ones: etaMax, etaMin, scale, probe line, orifice zone, fill height, the
'analytical' block of Eq. 23 with the nearest Table I preset) is written to
ONE file, system/siloParameters, which every dictionary of the case
#includes.  The dictionaries themselves are copied from the one template
tree etc/siloCase/ of the project.
"""
import math
import os
import re
import shlex
import shutil
import sys

from . import analytical, cli, mesh
from .tools import run, ToolError

TOP = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
TEMPLATE = os.path.join(TOP, "etc", "siloCase")

WEDGE_DEG = 5.0          # gdf.mesh makes 5-degree wedges (-dim axi)
G = 9.81

USAGE = """\
Usage: siloCase [OPTIONS]      (writes into -case DIR, default .)

A complete granularDarcyFoam case: mesh (siloMesh), 0/, constant/, system/,
the fill (setFields) and the orifice zone (topoSet).  Every value is in
system/siloParameters, which every dictionary #includes.  Then run
`granularDarcyFoam -case DIR`.

Geometry and mesh: siloMesh's options, in mm
  -shape -L -T -H -orifice -type -D -W -zo -dx -refine -ratio -mesher
  -outlet
  -tet -frontAndBack -noCheck           (see siloMesh -help)
Model (printed first, by siloCase and in system/siloParameters)
  -model dilatant|paper                                      [dilatant]
                        dilatant: dilating grains (-dilatancy
                        PailhaPouliquen) with Macdonald et al.'s (1979)
                        Ergun constants (-permeabilityCoeffs A=180,B=1.8),
                        the model for experiments (README, "Which model for
                        which scene"; the 3D and axi tutorials);
                        paper: the paper's incompressible continuum
                        (-dilatancy none) with Ergun's A 150, B 1.75 (the
                        2D-slice tutorials).  -dilatancy, -permeability and
                        -permeabilityCoeffs change one part of it
  -variant 3D|axi|2D|quasi2D   full 3D, 5-degree wedge, planar slice, or
                        planar slice with the Eq. 14 wall friction [3D]
  -thickness <mm>       2D/quasi2D slice thickness [= T]; 2D/quasi2D: -T is
                        the thickness of the real box (default = thickness)
Material and gas, SI units
  -d <m>                grain diameter                       [538e-6]
  -rhoP <kg/m3>         grain density                        [2500]
  -phib <->             bulk volume fraction                 [0.6]
  -Qair <m3/s>          air injected at the top, whole silo  [0]
  -gasModel none|Darcy|Forchheimer                           [Forchheimer]
  -permeability Ergun|Darcy|constant  permeabilityModel in gasProperties [Ergun]
  -permeabilityCoeffs <k=v,...>  entries of its <name>Coeffs [-model
                        dilatant with Ergun: A=180,B=1.8 (Macdonald et al.
                        1979, smooth spheres); otherwise the permeability
                        law's defaults, Ergun A 150, B 1.75]
  -etaMax <Pa s>        viscosity cap [100 rho_b sqrt(g L^3), rounded]
  -muW <->              wall friction (quasi2D, -frontAndBack walls) [0.1]
  -dilatancy <name>     dilatancyModel in granularProperties: none |
                        PailhaPouliquen [-model: dilatant PailhaPouliquen,
                        paper none]
  -dilatancyCoeffs <k=v,...>  entries of its <name>Coeffs [the model's
                        defaults], e.g. K=4,phiMin=0.3 (or 'K 4; phiMin 0.3;')
  -emptyAnnulus <k>     Beverloo's empty annulus: the grains leave through
                        D - k d only, the gas through the whole orifice
                        (siloMesh -rim k d/2; the axi wedge with
                        blockMesh); k 1.5 for spheres (Nedderman et al.
                        1982) [none]
  -top inject|open      top boundary of the gas: air injected at -Qair (0:
                        closed), or open to the atmosphere (p_f = 0) [inject]
  -silo <preset>        Table I preset of the analytical block [nearest]
  -analytical <file>    fitted parameters for the analytical block (the
                        preset file siloFit -o writes: silo, C0, beta, ...)
Run control
  -fill <mm>            fill height                          [0.8 H]
  -endTime <s>          [0.2]       -writeInterval <s>   [endTime/4]
  -maxCo <->            Courant limit of U and alpha         [0.2]
  -steadyStop <k=v,...> orificeMassFlow's steady-state stop: tolerance,
                        minWindow [s], windowFraction, restartWindow yes|no,
                        enabled yes|no; the ones not given keep their
                        defaults [tolerance=0.005,minWindow=0.02]
  -case <dir>           case directory (created)             [.]
  -clean                remove the results of an earlier run in the case
                        (time directories, processor*, postProcessing);
                        without it siloCase refuses such a case
  -continue             change a case that holds results, to run on from
                        its latest time: its own siloCase command line
                        (system/siloParameters) with the options given
                        here in place of its values, which may only be
                        -Qair -endTime -writeInterval -maxCo -steadyStop
                        -muW -etaMax -silo -analytical; rewrites
                        system/siloParameters and the boundary values
                        taken from it in the latest time (pf top Qair, U
                        frontAndBack muW), nothing else
  -help                 this text

Examples
  # the main tutorial's silo (Table I row 1, 12 L/min) as an axisymmetric
  # wedge, the dilatant model (tutorials/cylinderBottomDisk/axi)
  siloCase -case myRow1 -L 60 -H 150 -D 10 -variant axi -dx 1 -refine 1 \\
      -Qair 2e-4
  # cylinder L 80 mm, lateral disk D 15 mm at 30 mm, 12 L/min, 3D
  siloCase -case mySilo -L 80 -H 150 -orifice lateral -type disk -D 15 \\
      -zo 30 -Qair 2e-4 -dx 4 -refine 2
  # the paper's continuum in a quasi-2D box (tutorials/boxBottomSlot/2D)
  siloCase -case myBox -model paper -shape box -L 60 -T 3.5 -H 150 -D 10 \\
      -variant quasi2D -dx 1 -refine 1 -Qair 3.333e-5
"""

# siloMesh options that siloCase passes on (value options, flags); -dim
# and -thickness follow from -variant, -case is siloCase's own
MESH_OPTS = tuple(k for k in mesh.OPTS if k not in ("dim", "thickness",
                                                     "case"))
MESH_FLAGS = mesh.FLAGS
CASE_FLAGS = ("clean", "continue")
CASE_OPTS = {  # name: (type, default)
    "variant": (str, "3D"), "thickness": (float, None),
    "d": (float, 538e-6), "rhoP": (float, 2500.0), "phib": (float, 0.6),
    "Qair": (float, 0.0), "gasModel": (str, "Forchheimer"),
    "muW": (float, 0.1), "dilatancy": (str, None), "silo": (str, None),
    "dilatancyCoeffs": (str, ""), "top": (str, "inject"),
    "permeability": (str, None), "permeabilityCoeffs": (str, None),
    "model": (str, None),
    "maxCo": (float, 0.2),
    "fill": (float, None), "endTime": (float, 0.2),
    "writeInterval": (float, None), "case": (str, "."),
    "rhoF": (float, 1.2), "etaF": (float, 1.8e-5), "etaMax": (float, None),
    "analytical": (str, None), "steadyStop": (str, ""),
    "emptyAnnulus": (float, None),
}
# What -continue may change: values read from system/siloParameters only,
# which fit the mesh, the fill and the fields of the results
CONTINUE_OPTS = ("Qair", "endTime", "writeInterval", "maxCo", "steadyStop",
                 "muW", "etaMax", "silo", "analytical")
# orificeMassFlow's steadyStop entries (steadyStopDetector) and siloCase's
# defaults of them (the template's before -steadyStop)
STEADY_STOP = {"enabled": "switch", "tolerance": (0, 1), "minWindow": (0, None),
               "windowFraction": (0, 1), "restartWindow": "switch"}
STEADY_STOP_DEFAULT = (("tolerance", "0.005"), ("minWindow", "0.02"))
# The named models of -model: what each sets.  The default is the model the
# README recommends for experiments; a new default formulation is one line.
MODELS = {
    "dilatant": dict(dilatancy="PailhaPouliquen", permeability="Ergun",
                     permeabilityCoeffs="A=180,B=1.8"),
    "paper": dict(dilatancy="none", permeability="Ergun",
                  permeabilityCoeffs=""),
}
DEFAULT_MODEL = "dilatant"
VARIANTS = {"3D": "3", "axi": "axi", "2D": "2", "quasi2D": "2"}
GAS_MODELS = ("none", "Darcy", "Forchheimer")
PERMEABILITY_MODELS = ("Ergun", "Darcy", "constant")
PRESETS = tuple(analytical.PRESETS)   # etc/siloPresets


class CaseError(Exception):
    pass


def apply_model(c):
    """Fill -dilatancy, -permeability and -permeabilityCoeffs from -model
    where they are not given; c["modelLine"] says what was chosen."""
    name = c["model"] if c["model"] is not None else DEFAULT_MODEL
    if name not in MODELS:
        raise CaseError("-model '%s' unknown; valid: %s"
                        % (name, " | ".join(MODELS)))
    m = MODELS[name]
    changed = [k for k in ("dilatancy", "permeability", "permeabilityCoeffs")
               if c[k] is not None and c[k] != m[k]]
    if c["dilatancy"] is None:
        c["dilatancy"] = m["dilatancy"]
    if c["permeability"] is None:
        c["permeability"] = m["permeability"]
    if c["permeabilityCoeffs"] is None:
        # the model's constants belong to its permeability law
        c["permeabilityCoeffs"] = m["permeabilityCoeffs"] \
            if c["permeability"] == m["permeability"] else ""
    c["model"] = name
    c["modelLine"] = "model %s%s: %s" % (
        name, " (default)" if name == DEFAULT_MODEL else "",
        model_text(c["dilatancy"], c["permeability"],
                   c["permeabilityCoeffs"]))
    if changed:
        c["modelLine"] += ", changed by " + ", ".join("-" + k for k in changed)
    return c


def model_text(dilatancy, permeability, coeffs):
    """'dilatancyModel PailhaPouliquen, Ergun A 180 B 1.8'"""
    if coeffs:
        cs = coeffs_text(coeffs, "-permeabilityCoeffs").replace(";", "")
    else:
        cs = {"Ergun": "A 150 B 1.75"}.get(permeability, "defaults")
    return "dilatancyModel %s, %s %s" % (dilatancy, permeability, cs.strip())


def parse_args(argv):
    """Split argv into siloMesh's arguments and siloCase's own options."""
    opts = dict(CASE_OPTS)
    opts.update({k: (str, None) for k in MESH_OPTS})
    try:
        p, _ = cli.parse(argv, opts, MESH_FLAGS + CASE_FLAGS, USAGE)
    except cli.UsageError as err:
        raise CaseError(str(err))
    meshargs = []
    for k in MESH_OPTS:
        if p[k] is not None:
            meshargs += ["-" + k, p[k]]
    meshargs += ["-" + k for k in MESH_FLAGS if p[k]]
    return {k: p[k] for k in list(CASE_OPTS) + list(CASE_FLAGS)}, meshargs


def nearest_preset(p):
    """The Table I row whose orifice (bottom/lateral, disk/slot) matches;
    the silo shape breaks the tie (its class, gdf.mesh.shapes, says how)."""
    return mesh.shape_of(p).preset(p)


FITTED = ("C0", "C0l", "beta", "alphaD", "alphaW", "gamma2", "lambda", "xiPhi",
          "A")


def read_analytical(path):
    """'key value;' entries of a preset file (siloFit -o): silo and the
    fitted parameters of siloFlowModel."""
    import re
    try:
        text = re.sub(r"//.*", "", open(path).read())
    except OSError as err:
        raise CaseError("-analytical %s: %s" % (path, err))
    out = []
    for k, v in re.findall(r"(\w+)\s+([^;\s]+)\s*;", text):
        if k == "silo":
            if v not in PRESETS:
                raise CaseError("-analytical %s: silo %s unknown" % (path, v))
            out.append((k, v))
        elif k in FITTED:
            out.append((k, float(v)))
        else:
            raise CaseError("-analytical %s: '%s' is not a fitted parameter "
                            "(%s)" % (path, k, " ".join(FITTED)))
    return out


def steady_stop(spec):
    """-steadyStop 'k=v,...' -> [(key, value)], the defaults first, each
    key checked (name, number in range, or yes/no)."""
    out = dict(STEADY_STOP_DEFAULT)
    for kv in [x for x in spec.split(",") if x.strip()] if spec else []:
        k, _, v = kv.partition("=")
        k, v = k.strip(), v.strip()
        if k not in STEADY_STOP:
            raise CaseError("-steadyStop %s: '%s' unknown; valid: %s"
                            % (spec, k, ", ".join(STEADY_STOP)))
        rng = STEADY_STOP[k]
        if rng == "switch":
            if v not in ("yes", "no", "on", "off", "true", "false"):
                raise CaseError("-steadyStop %s: %s '%s': valid yes | no"
                                % (spec, k, v))
        else:
            try:
                x = float(v)
            except ValueError:
                raise CaseError("-steadyStop %s: %s '%s' is not a number"
                                % (spec, k, v))
            lo, hi = rng
            if not (x > lo and (hi is None or x < hi)):
                raise CaseError("-steadyStop %s: %s %s: valid range (%g, %s)"
                                % (spec, k, v, lo, "inf" if hi is None
                                   else "%g" % hi))
        out[k] = v
    return list(out.items())


def option_list(argv):
    """siloCase's argv as [(name, value or None for a flag)], in order;
    raises CaseError on an option without its value."""
    flags = MESH_FLAGS + CASE_FLAGS
    out, i = [], 0
    while i < len(argv):
        a = argv[i]
        if not a.startswith("-") or len(a) < 2:
            raise CaseError("unexpected argument '%s' (see -help)" % a)
        k = a[1:]
        if k in flags:
            out.append((k, None))
            i += 1
            continue
        if i + 1 >= len(argv):
            raise CaseError("option '%s' needs a value" % a)
        out.append((k, argv[i + 1]))
        i += 2
    return out


def merge_options(base, new, drop=("case", "clean", "continue")):
    """argv of base with the options of new in place of (or after) its
    values; the options in drop are left out.  Both are argv lists."""
    b, n = option_list(base), option_list(new)
    given = dict(n)
    out, seen = [], set()
    for k, v in b:
        if k in drop or k in seen:
            continue
        seen.add(k)
        out.append((k, given[k] if k in given else v))
    for k, v in n:
        if k not in seen and k not in drop:
            seen.add(k)
            out.append((k, v))
    argv = []
    for k, v in out:
        argv += ["-" + k] + ([] if v is None else [v])
    return argv


def recorded_command(case):
    """The siloCase argv that made case (system/siloParameters' header)."""
    f = os.path.join(case, "system", "siloParameters")
    try:
        text = open(f).read()
    except OSError as err:
        raise CaseError("%s: %s (not a siloCase case?)" % (f, err.strerror))
    m = re.search(r"^//   siloCase (.*)$", text, flags=re.M)
    if not m:
        raise CaseError("%s: no '//   siloCase ...' command line in its "
                        "header" % f)
    return shlex.split(m.group(1))


def derive(c, meshargs):
    """All parameters of the case (SI units) from the command line: the
    siloMesh parameter dict p (mm) and the siloParameters entries."""
    apply_model(c)
    if c["variant"] not in VARIANTS:
        raise CaseError("-variant '%s' unknown; valid: %s"
                        % (c["variant"], " | ".join(VARIANTS)))
    if c["gasModel"] not in GAS_MODELS:
        raise CaseError("-gasModel '%s' unknown; valid: %s"
                        % (c["gasModel"], " | ".join(GAS_MODELS)))
    if c["silo"] is not None and c["silo"] not in PRESETS:
        raise CaseError("-silo '%s' unknown; valid: %s"
                        % (c["silo"], " | ".join(PRESETS)))
    for k in ("d", "rhoP", "endTime", "rhoF", "etaF", "etaMax"):
        if c[k] is not None and not c[k] > 0:
            raise CaseError("-%s %g: must be > 0" % (k, c[k]))
    if not 0 < c["phib"] < 1:
        raise CaseError("-phib %g: valid range (0, 1)" % c["phib"])
    if c["top"] not in ("inject", "open"):
        raise CaseError("-top %s: valid: inject, open" % c["top"])
    if c["top"] == "open" and c["Qair"] != 0:
        raise CaseError("-top open with -Qair %g: an open top injects no air"
                        % c["Qair"])
    for opt in ("dilatancyCoeffs", "permeabilityCoeffs"):
        if c[opt]:
            coeffs_text(c[opt], "-" + opt)       # refused before writing
    if c["dilatancyCoeffs"] and c["dilatancy"] == "none":
        raise CaseError("-dilatancyCoeffs with dilatancyModel none (%s): it "
                        "has no coefficients; -dilatancy PailhaPouliquen or "
                        "-model dilatant" % (
                            "-dilatancy none" if c["model"] != "paper"
                            else "-model paper"))
    if c["permeability"] not in PERMEABILITY_MODELS:
        raise CaseError("-permeability '%s' unknown; valid: %s"
                        % (c["permeability"], " | ".join(PERMEABILITY_MODELS)))
    stop = steady_stop(c["steadyStop"])
    if not 0 < c["maxCo"] <= 2:
        raise CaseError("-maxCo %g: valid range (0, 2]" % c["maxCo"])
    if c["Qair"] < 0:
        raise CaseError("-Qair %g: must be >= 0" % c["Qair"])
    if c["muW"] < 0:
        raise CaseError("-muW %g: must be >= 0" % c["muW"])
    variant = c["variant"]
    planar = VARIANTS[variant] == "2"
    margs = list(meshargs)
    Tbox = None
    if planar:
        # the real box thickness T and the slice thickness
        if "-T" in margs:
            k = margs.index("-T")
            Tbox = float(margs[k + 1])
            del margs[k:k + 2]
        th = c["thickness"] if c["thickness"] is not None else Tbox
        if th is not None:
            margs += ["-thickness", "%.10g" % th]
    elif c["thickness"] is not None:
        raise CaseError("-thickness is for -variant 2D or quasi2D")
    margs += ["-dim", VARIANTS[variant]]
    if c["emptyAnnulus"] is not None:
        if "-rim" in margs:
            raise CaseError("-emptyAnnulus and -rim: give one (-rim is the "
                            "rim's width in mm, -emptyAnnulus k makes it "
                            "k d/2)")
        if not 0 <= c["emptyAnnulus"] <= 5:
            raise CaseError("-emptyAnnulus %g: valid range [0, 5] (Beverloo's"
                            " k, about 1.5 for spheres)" % c["emptyAnnulus"])
        margs += ["-rim", "%.10g" % (c["emptyAnnulus"] * c["d"] / 2 * 1e3)]
    try:
        p = mesh.validate(mesh.parse_args(margs))
    except mesh.ParamError as err:
        raise CaseError(str(err))
    if planar:
        p["Tbox"] = Tbox if Tbox is not None else p["T"]
    mm = 1e-3
    L, H, D = p["L"] * mm, p["H"] * mm, p["D"] * mm
    # whole silo / mesh
    if variant == "axi":
        scale = 360.0 / WEDGE_DEG
        W = D
    elif planar:
        scale = p["Tbox"] / p["T"]
        W = p["Tbox"] * mm
    else:
        scale = 1.0
        W = p["W"] * mm
    rhob = c["phib"] * c["rhoP"]
    d = c["d"]
    fill = (c["fill"] if c["fill"] is not None else 0.8 * p["H"]) * mm
    if not 0 < fill <= H:
        raise CaseError("-fill %g: valid range (0, H = %g] mm"
                        % (fill / mm, p["H"]))
    wi = c["writeInterval"] if c["writeInterval"] is not None \
        else c["endTime"] / 4
    shape = mesh.shape_of(p)
    centre = tuple(x * mm for x in shape.centre(p))
    if variant == "axi":
        probe = ((2e-4, 0, 0), (2e-4, 0, H), int(round(p["H"])) + 1)
    else:
        probe = ((0, 0, 5e-4), (0, 0, H - 5e-4), int(round(p["H"])))
    fitted = read_analytical(c["analytical"]) if c["analytical"] else []
    silo = dict(fitted).get("silo") or c["silo"] or nearest_preset(p)
    fitted = [(k, v) for k, v in fitted if k != "silo"]
    analytical = [("silo", silo), ("L", L), ("D", D)]
    if p["type"] == "slot" or planar:
        analytical.append(("W", W))
    # the grains and gas come from the models' dictionaries
    # (siloFlowModel::caseModel), Qair from the entry above it
    analytical += [("Qair", "$Qair")] + fitted
    par = {
        "variant": variant, "shape": p["shape"], "orificePosition":
        p["orifice"], "orificeShape": p["type"], "L": L, "H": H, "D": D,
        "W": W, "d": d, "rhoP": c["rhoP"], "phib": c["phib"],
        "rhoF": c["rhoF"], "etaF": c["etaF"], "Qair": c["Qair"],
        "gasModel": c["gasModel"], "muW": c["muW"],
        "dilatancyModel": c["dilatancy"], "top": c["top"],
        "dilatancyCoeffs": c["dilatancyCoeffs"],
        "permeabilityModel": c["permeability"],
        "permeabilityCoeffs": c["permeabilityCoeffs"],
        "etaMax": c["etaMax"] if c["etaMax"] is not None
        else float(round(100 * rhob * math.sqrt(G * L ** 3))),
        "etaMin": float("%.1g" % (rhob * d * math.sqrt(G * d))),
        "model": c["modelLine"],
        "scale": scale, "fill": fill, "endTime": c["endTime"],
        "maxCo": c["maxCo"], "steadyStop": stop,
        "writeInterval": wi, "orificeCentre": centre,
        "orificeRadius": D / 2,
        "orificePatches": ("orifice", "orificeRim") if p["rim"] > 0
        else ("orifice",), "probeStart": probe[0], "probeEnd": probe[1],
        "probePoints": probe[2], "analytical": analytical,
    }
    if shape.thickness:
        par["T"] = (p["Tbox"] if planar else p["T"]) * mm
    for k, v, comment in shape.case_entries(p):
        par[k] = v
        COMMENTS.setdefault(k, comment)
    if p["orifice"] == "lateral":
        par["zo"] = p["zo"] * mm
    if planar:
        par["thickness"] = p["T"] * mm
    if variant == "quasi2D":
        par["wallFrictionGap"] = par["T"]
    return p, margs, par


def fmt(v):
    if isinstance(v, str):
        return v
    if isinstance(v, tuple):
        return "(" + " ".join(fmt(x) for x in v) + ")"
    if isinstance(v, int):
        return "%d" % v
    return "%.10g" % v


# The entries each model dictionary reads, written there (with their values)
# and nowhere else: siloParameters holds what the system/ and 0/ files and
# the tools take (geometry, mesh-derived values, run control, Qair, scale)
MODEL_DICTS = {
    os.path.join("constant", "granularProperties"):
        ("phib", "d", "rhoP", "etaMax", "etaMin", "dilatancyModel"),
    os.path.join("constant", "gasProperties"):
        ("rhoF", "etaF", "gasModel", "permeabilityModel"),
}
MODEL_KEYS = tuple(k for keys in MODEL_DICTS.values() for k in keys)

COMMENTS = {
    "L": "silo width: cylinder diameter or box width (x) [m]",
    "T": "box thickness (y) [m]", "H": "silo height [m]",
    "D": "orifice diameter, slot length (bottom) or height (lateral) [m]",
    "W": "orifice width (slot; disk: D; 2D: T) [m]",
    "zo": "lateral orifice bottom edge above the floor [m]",
    "thickness": "2D slice thickness [m]",
    "Qair": "air injected at the top, whole silo [m3/s]",
    "etaMax": "100 rho_b sqrt(g L^3), rho_b = phib rhoP [Pa s]",
    "etaMin": "rho_b d sqrt(g d), one significant digit [Pa s]",
    "scale": "whole silo / mesh: 360/%g (axi), T/thickness (2D), 1 (3D)"
    % WEDGE_DEG,
    "fill": "fill height [m]",
    "orificeCentre": "orifice centre [m]",
    "orificeRadius": "orificeZone sphere radius D/2 [m]",
    "orificePatches": "the orifice's patches: orifice and its grain-free "
    "rim orificeRim (-emptyAnnulus)",
    "probeStart": "axis probe line (axi: just off the axis) [m]",
    "wallFrictionGap": "quasi2D: gap of the Eq. 14 wall friction = T [m]",
    "dilatancyModel": "none | PailhaPouliquen",
    "permeabilityModel": "Ergun | Darcy | constant",
    "top": "gas at the top: inject (Qair, 0 = closed) | open (p_f = 0)",
    "gamgCoarsestCells": "system/fvSolution: GAMG nCellsInCoarsestLevel of "
    "p_rgh and pf, cells/100 in [10, 500]",
}


def parameters_text(par, cmdline):
    out = ["// siloCase " + par["model"],
           "FoamFile { version 2.0; format ascii; class dictionary; "
           "object siloParameters; }",
           "// Written by siloCase: the geometry, the derived values (scale, "
           "probes,",
           "// zone, fill, analytical) and the run control that system/ and "
           "0/ #include;",
           "// the models' own entries are in constant/granularProperties "
           "and gasProperties.",
           "// Change a silo by running siloCase again, e.g.",
           "//   siloCase " + cmdline, ""]
    for k, v in par.items():
        if k in ("analytical", "dilatancyCoeffs", "permeabilityCoeffs",
                 "model", "steadyStop", "wallFrictionGap") + MODEL_KEYS:
            continue
        c = COMMENTS.get(k)
        line = "%-16s %s;" % (k, fmt(v))
        out.append(line + ("  // " + c if c else ""))
    out += ["steadyStop { %s }  // system/controlDict: orificeMassFlow "
            "steadyStop" % " ".join("%s %s;" % kv for kv in par["steadyStop"])]
    out += ["", "// Eq. 23 for this silo: the geometry above with the fitted "
            "parameters of", "// the nearest Table I preset (siloFlowModel), "
            "the grains and gas of the", "// models' dictionaries; read by "
            "orificeMassFlow (controlDict) and the solver", "analytical", "{"]
    for k, v in par["analytical"]:
        out.append("    %-8s %s;" % (k, fmt(v)))
    out += ["}", ""]
    return "\n".join(out)


def coeffs_text(spec, option="-dilatancyCoeffs"):
    """'K=4,b=0.31' (no spaces: safe through the tutorials' Allrun) or
    'K 4; b 0.31;' -> 'K 4; b 0.31;'"""
    if "=" not in spec:
        if not re.fullmatch(r"\s*(\w+\s+[^;\s]+\s*;\s*)+", spec):
            raise CaseError("%s '%s': expected key=value,... or 'key value; ...'"
                            % (option, spec))
        return spec
    out = []
    for kv in spec.split(","):
        k, _, v = kv.partition("=")
        if not k or not v:
            raise CaseError("%s %s: expected key=value,..." % (option, spec))
        out.append("%s %s;" % (k.strip(), v.strip()))
    return " ".join(out)


def render_model_dicts(case, par):
    """constant/granularProperties and gasProperties from their templates
    with the model entries' values filled in (no #include of
    siloParameters: each model reads its own entries, and the solver's
    keyword check sees only them), the coefficients sub-dictionaries and
    the quasi-2D wall friction appended."""
    for rel, keys in MODEL_DICTS.items():
        text = open(os.path.join(TEMPLATE, rel)).read()
        text = re.sub(r'^#include\s+"[^"]*siloParameters"\s*\n', "", text,
                      flags=re.M)
        for k in keys:
            text = re.sub(r"\$%s\b" % k, fmt(par[k]), text)
        left = re.findall(r"\$(\w+)", re.sub(r"//.*", "", text))
        if left:
            raise CaseError("%s template: no value for $%s" % (rel, left[0]))
        open(os.path.join(case, rel), "w").write(text)
    gp = os.path.join(case, "constant", "granularProperties")
    if par["dilatancyCoeffs"]:
        with open(gp, "a") as f:
            f.write("%sCoeffs { %s }\n" % (par["dilatancyModel"],
                                           coeffs_text(par["dilatancyCoeffs"])))
    if par["permeabilityCoeffs"]:
        with open(os.path.join(case, "constant", "gasProperties"), "a") as f:
            f.write("%sCoeffs { %s }\n" % (
                par["permeabilityModel"],
                coeffs_text(par["permeabilityCoeffs"], "-permeabilityCoeffs")))
    if par["variant"] == "quasi2D":
        with open(gp, "a") as f:
            f.write("\n// Quasi-2D wall friction (Eq. 14): Coulomb friction "
                    "muW p on the front and\n// back walls, W = T apart, "
                    "averaged across the thickness.\n"
                    "wallFriction { W %s; muW %s; }\n"
                    % (fmt(par["wallFrictionGap"]), fmt(par["muW"])))


def write_case(case, par, cmdline):
    """Copy the template tree, render the model dictionaries and write
    system/siloParameters."""
    for d in ("0", "0.orig"):
        shutil.rmtree(os.path.join(case, d), ignore_errors=True)
    for root, _, files in os.walk(TEMPLATE):
        rel = os.path.relpath(root, TEMPLATE)
        dest = os.path.join(case, "0.orig" if rel == "0" else rel)
        os.makedirs(dest, exist_ok=True)
        for f in files:
            if f == "README.md" or \
                    (f == "poreGasDiagnostics" and par["gasModel"] == "none") \
                    or (f == "dilatancyDiagnostics"
                        and par["dilatancyModel"] == "none"):
                continue
            shutil.copyfile(os.path.join(root, f), os.path.join(dest, f))
    for name, off in (("poreGasDiagnostics", par["gasModel"] == "none"),
                      ("dilatancyDiagnostics",
                       par["dilatancyModel"] == "none")):
        stale = os.path.join(case, "system", name)
        if off and os.path.exists(stale):
            os.remove(stale)
    render_model_dicts(case, par)
    if par["top"] == "open":
        pf = os.path.join(case, "0.orig", "pf")
        txt = open(pf).read()
        new = re.sub(r"^(\s*top\s*)\{[^}]*\}",
                     r"\1{ type fixedValue; value uniform 0; }  // open top",
                     txt, count=1, flags=re.M)
        if new == txt:
            raise CaseError("0/pf template has no top entry")
        open(pf, "w").write(new)
    with open(os.path.join(case, "system", "siloParameters"), "w") as f:
        f.write(parameters_text(par, cmdline))
    shutil.copytree(os.path.join(case, "0.orig"), os.path.join(case, "0"))


def mesh_cells(case):
    """The cell count of case's mesh (the owner file's note)."""
    owner = os.path.join(case, "constant", "polyMesh", "owner")
    try:
        with open(owner) as f:
            m = re.search(r"nCells:\s*(\d+)", f.read(4096))
    except OSError:
        m = None
    if not m:
        raise CaseError("%s: no cell count (nCells) in its header" % owner)
    return int(m.group(1))


def gamg_coarsest_cells(cells):
    """nCellsInCoarsestLevel of the p_rgh and pf multigrid: a hundredth of
    the cells, within [10, 500] (validation/scaling, "The coarsest GAMG
    level"). OpenFOAM makes one agglomeration per mesh, so the two solves
    must share the value."""
    return int(min(500, max(10, round(cells/100.0))))


def results(case):
    """Results of an earlier run in case: time directories > 0,
    processor*, postProcessing."""
    out = []
    for d in sorted(os.listdir(case)) if os.path.isdir(case) else []:
        try:
            if float(d) > 0:
                out.append(d)
        except ValueError:
            if d.startswith("processor") or d == "postProcessing":
                out.append(d)
    return out


def time_dirs(case):
    """The time directories of case: [(value, name)], oldest first."""
    out = []
    for d in os.listdir(case) if os.path.isdir(case) else []:
        try:
            out.append((float(d), d))
        except ValueError:
            pass
    return sorted(out)


def set_entry(case, fname, key, value):
    """key (a/b/c) of the field file fname (relative to case) set to value
    with foamDictionary, if the entry is there; at precision 17 the values
    rewritten are the doubles read, so nothing of the field changes.
    Returns whether it was set."""
    rc, _ = run(["foamDictionary", "-entry", key, fname], case)
    if rc:
        return False
    rc, text = run(["foamDictionary", "-precision", "17", "-entry", key,
                    "-set", value, fname], case, "log.siloCase.continue")
    if rc:
        raise CaseError("foamDictionary could not set %s in %s/%s: %s"
                        % (key, case, fname, text.strip()[-300:]))
    return True


def continue_case(argv, c):
    """siloCase -continue: the case's recorded command line with the
    options of argv in place of its values -> system/siloParameters and
    the boundary values of the latest time taken from it."""
    case = os.path.abspath(c["case"])
    if c["clean"]:
        raise CaseError("-continue keeps the results, -clean removes them: "
                        "give one of them")
    given = [k for k, _ in option_list(argv)
             if k not in ("case", "continue")]
    bad = [k for k in given if k not in CONTINUE_OPTS]
    if bad:
        raise CaseError("-continue with %s: it would not fit the mesh, the "
                        "fill, the model or the fields of the results in %s; "
                        "valid with -continue: %s (for another silo or "
                        "model make a new case)"
                        % (" ".join("-" + k for k in bad), case,
                           " ".join("-" + k for k in CONTINUE_OPTS)))
    merged = merge_options(recorded_command(case), argv)
    c2, meshargs = parse_args(merged)
    p, margs, par = derive(c2, meshargs)
    times = time_dirs(case)
    latest = times[-1] if times else (0.0, "0")
    if not par["endTime"] > latest[0]:
        raise CaseError("-endTime %g: the latest time of %s is %s; valid "
                        "range (%s, inf)" % (par["endTime"], case, latest[1],
                                             latest[1]))
    par["gamgCoarsestCells"] = gamg_coarsest_cells(mesh_cells(case))
    return case, merged, p, par, latest[1]


def write_continued(case, merged, par, latest):
    """Rewrite system/siloParameters and set what the latest time's fields
    took from it (the serial case and each processor directory)."""
    changed = []
    if latest != "0":        # 0/ #includes siloParameters
        dirs = [latest] + sorted(
            os.path.join(d, latest) for d in os.listdir(case)
            if d.startswith("processor")
            and os.path.isdir(os.path.join(case, d, latest)))
        for d in dirs:
            if set_entry(case, os.path.join(d, "pf"), "boundaryField/top/Qair",
                         "constant %s" % fmt(par["Qair"])):
                changed.append(os.path.join(d, "pf") + " top Qair")
            if set_entry(case, os.path.join(d, "U"),
                         "boundaryField/frontAndBack/muW", fmt(par["muW"])):
                changed.append(os.path.join(d, "U") + " frontAndBack muW")
    render_model_dicts(case, par)
    with open(os.path.join(case, "system", "siloParameters"), "w") as f:
        f.write(parameters_text(par, recorded(merged)))
    return changed


def recorded(argv):
    """argv as the command line written into siloParameters' header: shell
    quoted, the -analytical file as an absolute path (siloCase -continue
    and bin/siloMeshStudy read it from elsewhere)."""
    out = list(argv)
    for i in range(len(out) - 1):
        if out[i] == "-analytical":
            out[i + 1] = os.path.abspath(out[i + 1])
    return shlex.join(out)


def main(argv=None):
    argv = sys.argv[1:] if argv is None else argv
    try:
        c, meshargs = parse_args(argv)
        if c["continue"]:
            case, merged, p, par, latest = continue_case(argv, c)
            print("siloCase: " + par["model"])
            changed = write_continued(case, merged, par, latest)
            print("siloCase: -continue: wrote %s/system/siloParameters%s; "
                  "run on: granularDarcyFoam -case %s (startFrom latestTime, "
                  "%s)" % (case, "".join("; set " + x for x in changed),
                           case, latest))
            return 0
        p, margs, par = derive(c, meshargs)
    except CaseError as err:
        sys.stderr.write("siloCase: error: %s\n" % err)
        return 2
    case = os.path.abspath(c["case"])
    old = results(case)
    if old and not c["clean"]:
        sys.stderr.write("siloCase: error: %s holds results of an earlier run "
                         "(%s): a new mesh would not fit them; remove them or "
                         "add -clean\n" % (case, " ".join(old[:6])))
        return 2
    for d in old:
        shutil.rmtree(os.path.join(case, d), ignore_errors=True)
    os.makedirs(case, exist_ok=True)
    cmdline = recorded(argv)
    print("siloCase: " + par["model"])
    print("siloCase: %s %s silo, %s %s orifice, variant %s -> %s"
          % (p["shape"], "L %g H %g mm" % (p["L"], p["H"]), p["orifice"],
             p["type"], par["variant"], case))
    rc = mesh.main(margs + ["-case", case])
    if rc:
        return rc
    try:
        par["gamgCoarsestCells"] = gamg_coarsest_cells(mesh_cells(case))
        write_case(case, par, cmdline)
        run(["setFields"], case, "log.siloCase.setFields", check=True)
        run(["topoSet"], case, "log.siloCase.topoSet", check=True)
    except (CaseError, ToolError) as err:
        sys.stderr.write("siloCase: error: %s\n" % err)
        return 1
    print("siloCase: etaMax %g Pa s, scale %g, analytical silo %s "
          "(L %g D %g mm), Qair %g m3/s, gasModel %s, dilatancyModel %s"
          % (par["etaMax"], par["scale"], dict(par["analytical"])["silo"],
             par["L"] * 1e3, par["D"] * 1e3, par["Qair"], par["gasModel"],
             par["dilatancyModel"]))
    print("siloCase: wrote %s/system/siloParameters; run: "
          "granularDarcyFoam -case %s" % (case, case))
    return 0
