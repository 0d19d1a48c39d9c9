# ---------------------------------------------------------------------------
# granularDarcyFoam: gdf.mesh (command line: bin/siloMesh)
#
# Parametric meshes of flat-bottomed silos (cylinder or rectangular box) with
# a bottom or lateral orifice, written to constant/polyMesh of an OpenFOAM
# case.  Inputs in mm, mesh in metres.  Gravity along -z, floor at z = 0,
# silo axis = z axis, lateral orifices on the +x wall.
#
# Routes:
#   gmsh (default)   built-in kernel: recombined (quad) floor mesh extruded
#                    with Layers in stacked stages -> hexahedra (a few
#                    prisms where Blossom leaves triangles).  A lateral
#                    disk on a cylinder becomes an area-exact staircase of
#                    wall faces (one extrusion stage per row of cells).
#                    OpenCASCADE kernel + tetrahedra for -tet and for a
#                    lateral disk on a box wall (true circular imprint).
#   blockMesh        box silos with slot orifices (3D), planar 2D (-dim 2)
#                    and axisymmetric wedges (-dim axi).
#
# Run `siloMesh -help` for the options.  See
# tutorials/resources/mesh/README.md for examples and measured statistics.
# ---------------------------------------------------------------------------
import math
import os
import re
import shutil
import subprocess
import sys
import time

from . import cli, polymesh

USAGE = """\
Usage: siloMesh [OPTIONS]     (run inside an OpenFOAM case, or use -case DIR)

Parametric silo mesh, inputs in mm, mesh written in metres to
constant/polyMesh.  Floor at z = 0, gravity along -z, the silo axis is the z
axis, lateral orifices sit on the +x wall.  Patches: walls (wall),
orifice (patch), top (patch), and front/back (empty or wedge) in 2D/axi.

Geometry
  -shape cylinder|box   silo cross-section                [cylinder]
  -L <mm>               cylinder diameter or box width (x) [40 cyl, 60 box]
  -T <mm>               box thickness (y)                  [= L]
  -H <mm>               height                             [540 cyl, 500 box]
  -orifice bottom|lateral                                  [bottom]
  -type disk|slot       disk of diameter D, or rectangle D x W
                                          [disk cyl, slot box]
  -D <mm>               orifice diameter, slot length (bottom, along x)
                        or slot height (lateral)           [10]
  -W <mm>               slot width (along y)  [box: T; cylinder: D]
  -zo <mm>              lateral orifice bottom edge above the floor [20]
Mesh
  -dx <mm>              base cell size                     [3]
  -refine <mm>          cell size at the orifice           [dx/2]
  -ratio <r>            max cell-to-cell growth ratio      [1.2]
  -mesher gmsh|blockMesh                                   [gmsh]
  -dim 3|2|axi          3D, planar 2D slice (x-z plane, one cell in y,
                        front/back empty; box, blockMesh) or 5-degree
                        axisymmetric wedge about z (cylinder with bottom
                        disk, blockMesh)                   [3]
  -thickness <mm>       2D slice thickness (y)             [dx]
  -outlet <mm>          an outlet column: the orifice's cross-section
                        extruded this deep out of the silo (down below a
                        bottom orifice, along +x beside a lateral slot);
                        its sides and end are the patch orifice (group
                        outletColumn, open to the room), the orifice plane
                        is interior, so the grains fall out through it
                        and the gas leaves through the falling jet; not
                        with -tet or a lateral disk        [0: none]
  -tet                  gmsh: tetrahedra (OpenCASCADE, true round/curved
                        orifice edges) instead of extruded hexahedra
  -frontAndBack         3D box, blockMesh: the y = +-T/2 walls become their
                        own wall patch frontAndBack (for a friction wall
                        condition such as granularFrictionWall)
  -case <dir>           case directory                     [.]
  -noCheck              skip checkMesh (not recommended)
  -help                 this text

Examples
  siloMesh -shape cylinder -L 60 -D 10                      # Table I, bottom
  siloMesh -L 40 -orifice lateral -type slot -D 10 -W 10 -zo 20
  siloMesh -shape box -L 60 -T 3.5 -H 500 -D 10 -mesher blockMesh
  siloMesh -shape box -L 60 -H 500 -D 10 -dim 2 -dx 1
  siloMesh -shape cylinder -L 40 -D 10 -dim axi -dx 1

Orifice shapes on the hexahedral routes: circles are polygons through the
boundary nodes with an area-preserving radius (floor and wall areas exact);
a lateral slot's W on a cylinder is its width developed along the wall
(area exactly D*W); a lateral disk on a cylinder is a staircase of wall
faces, rows of height ~refine, with area exactly pi D^2/4 and the disk's
centroid.  -tet imprints the true shape (area within ~1-2 %).

Files left in the case: system/blockMeshDict or silo.geo/silo.msh,
log.siloMesh.* (mesher and checkMesh output).  Exit status non-zero on
invalid parameters or failed checkMesh.
"""


class ParamError(Exception):
    pass


def die(msg, code=1):
    sys.stderr.write("siloMesh: error: %s\n" % msg)
    sys.exit(code)


# --------------------------------------------------------------- arguments

OPTS = {  # name: (type, default)
    "shape": (str, "cylinder"), "L": (float, None), "T": (float, None),
    "H": (float, None), "orifice": (str, "bottom"), "type": (str, None),
    "D": (float, 10.0), "W": (float, None), "zo": (float, 20.0),
    "dx": (float, 3.0), "refine": (float, None), "ratio": (float, 1.2),
    "mesher": (str, "gmsh"), "dim": (str, "3"), "thickness": (float, None),
    "outlet": (float, 0.0), "case": (str, "."),
}
FLAGS = ("tet", "noCheck", "frontAndBack")


def parse_args(argv):
    try:
        return cli.parse(argv, OPTS, FLAGS, USAGE)[0]
    except cli.UsageError as err:
        raise ParamError(str(err))


def choose(p, key, valid):
    if p[key] not in valid:
        raise ParamError("-%s '%s' unknown; valid: %s"
                         % (key, p[key], " | ".join(valid)))


def validate(p):
    """Fill defaults and check ranges; returns the parameter dict."""
    choose(p, "shape", ("cylinder", "box"))
    choose(p, "orifice", ("bottom", "lateral"))
    choose(p, "mesher", ("gmsh", "blockMesh"))
    choose(p, "dim", ("3", "2", "axi"))
    cyl = p["shape"] == "cylinder"
    if p["L"] is None:
        p["L"] = 40.0 if cyl else 60.0
    if p["H"] is None:
        p["H"] = 540.0 if cyl else 500.0
    if p["T"] is None:
        p["T"] = p["L"]
    if p["type"] is None:
        p["type"] = "disk" if (cyl and p["dim"] != "2") else "slot"
    choose(p, "type", ("disk", "slot"))
    if p["refine"] is None:
        p["refine"] = p["dx"] / 2.0
    L, T, H, D = p["L"], p["T"], p["H"], p["D"]
    for k in ("L", "H", "D", "dx", "refine"):
        if not p[k] > 0:
            raise ParamError("-%s %g: must be > 0" % (k, p[k]))
    if cyl and p["T"] != p["L"]:
        raise ParamError("-T is for box silos only (cylinder diameter is -L)")
    if not T > 0:
        raise ParamError("-T %g: must be > 0" % T)
    if not p["ratio"] >= 1.0:
        raise ParamError("-ratio %g: valid range >= 1" % p["ratio"])
    if p["refine"] > p["dx"]:
        raise ParamError("-refine %g: valid range (0, dx=%g]"
                         % (p["refine"], p["dx"]))
    if p["dx"] > min(L, H) / 2:
        raise ParamError("-dx %g: valid range (0, %g] (half of min(L, H))"
                         % (p["dx"], min(L, H) / 2))

    dim = p["dim"]
    if dim == "2":
        if cyl:
            raise ParamError("-dim 2 needs -shape box (planar x-z slice)")
        if p["type"] != "slot":
            raise ParamError("-dim 2: -type must be slot (orifice D wide)")
        p["mesher"] = "blockMesh"
        if p["thickness"] is None:
            p["thickness"] = p["dx"]
        p["T"] = p["thickness"]
        p["W"] = p["T"]
    elif dim == "axi":
        if not cyl or p["orifice"] != "bottom" or p["type"] != "disk":
            raise ParamError("-dim axi needs -shape cylinder -orifice bottom "
                             "-type disk (centred bottom disk)")
        p["mesher"] = "blockMesh"
    if p["thickness"] is not None and dim != "2":
        raise ParamError("-thickness is for -dim 2 only")
    if p["outlet"] < 0:
        raise ParamError("-outlet %g: valid range >= 0 (0: none)"
                         % p["outlet"])

    if p["W"] is None:
        p["W"] = (T if not cyl else D) if p["type"] == "slot" else D
    W = p["W"]
    if p["type"] == "disk":
        W = p["W"] = D
    if not W > 0:
        raise ParamError("-W %g: must be > 0" % W)

    # does the orifice fit?
    if p["orifice"] == "bottom":
        if cyl:
            if p["type"] == "disk" and not D < L:
                raise ParamError("-D %g: bottom disk needs 0 < D < L = %g"
                                 % (D, L))
            if p["type"] == "slot" and not math.hypot(D, W) < L:
                raise ParamError(
                    "-D %g -W %g: bottom slot must fit in the floor, "
                    "sqrt(D^2+W^2) < L = %g" % (D, W, L))
        else:
            if p["type"] == "disk" and not D < min(L, T):
                raise ParamError("-D %g: bottom disk needs 0 < D < min(L, T)"
                                 " = %g" % (D, min(L, T)))
            if p["type"] == "slot":
                if not D < L:
                    raise ParamError("-D %g: bottom slot needs 0 < D < L = %g"
                                     % (D, L))
                if W > T * (1 + 1e-12):
                    raise ParamError("-W %g: bottom slot needs 0 < W <= T "
                                     "= %g" % (W, T))
                p["W"] = W = min(W, T)
    else:
        zo = p["zo"]
        if zo < 0:
            raise ParamError("-zo %g: valid range [0, H - D) = [0, %g)"
                             % (zo, H - D))
        if not zo + D < H:
            raise ParamError("-zo %g -D %g: orifice top zo + D = %g must be "
                             "below the top H = %g" % (zo, D, zo + D, H))
        across = L if cyl else T
        if cyl and not W < L:
            raise ParamError("-%s %g: lateral orifice needs width < L = %g"
                             % ("D" if p["type"] == "disk" else "W", W, L))
        if not cyl and W > T * (1 + 1e-12):
            raise ParamError("-%s %g: lateral orifice on the +x wall needs "
                             "width <= T = %g"
                             % ("D" if p["type"] == "disk" else "W", W, T))
        if not cyl:
            p["W"] = W = min(W, T)
        del across

    if p["mesher"] == "blockMesh" and dim == "3":
        if cyl or p["type"] != "slot":
            raise ParamError("-mesher blockMesh (3D) needs -shape box "
                             "-type slot; use -mesher gmsh otherwise")
    if p["tet"] and p["mesher"] != "gmsh":
        raise ParamError("-tet needs -mesher gmsh")
    if p["frontAndBack"] and not (p["mesher"] == "blockMesh" and dim == "3"):
        raise ParamError("-frontAndBack needs a 3D box meshed with "
                         "-mesher blockMesh")
    if p["outlet"] > 0:
        if p["tet"] or (p["orifice"] == "lateral" and p["type"] == "disk"
                        and dim == "3"):
            raise ParamError("-outlet: not for -tet meshes or lateral disks "
                             "(their orifice faces are not planar); valid "
                             "with bottom orifices and lateral slots")
    return p


# ------------------------------------------------------------ 1D grading

def graded_sizes(length, h0, h1, ratio):
    """Cell sizes over a segment: h0 at the start, growing by at most
    'ratio' per cell to h1, then uniform h1; scaled to sum to 'length'."""
    if length <= 0:
        return []
    if h0 >= h1 or ratio <= 1.0 + 1e-9:
        n = max(1, int(round(length / h1)))
        return [length / n] * n
    g = []
    h = h0
    while h < h1 and sum(g) + h <= length:
        g.append(h)
        h *= ratio
    rest = length - sum(g)
    nu = int(round(rest / h1))
    if nu == 0:
        if not g:
            return [length]
        s = length / sum(g)
        return [x * s for x in g]
    return g + [rest / nu] * nu


def uniform_sizes(length, h):
    n = max(1, int(math.ceil(length / h - 1e-9)))
    return [length / n] * n


def segments(sizes):
    """Split a size list into (length, n, expansion) runs: a graded run and
    a uniform run, for blockMesh (each run becomes its own block)."""
    runs = []
    i = 0
    n = len(sizes)
    while i < n:
        j = i + 1
        uniform = j < n and abs(sizes[j] - sizes[i]) < 1e-9 * sizes[i]
        if uniform:
            while j < n and abs(sizes[j] - sizes[i]) < 1e-9 * sizes[i]:
                j += 1
        else:
            while j < n and abs(sizes[j] - sizes[j - 1]) > 1e-9 * sizes[i]:
                j += 1
            # keep the last graded cell out if a uniform run follows
        runs.append((sum(sizes[i:j]), j - i,
                     sizes[j - 1] / sizes[i] if j - i > 1 else 1.0))
        i = j
    return runs


class Axis:
    """Breakpoints along one direction: list of (x0, x1, sizes)."""

    def __init__(self):
        self.iv = []

    def add(self, x0, x1, sizes):
        self.iv.append((x0, x1, sizes))

    def blockruns(self):
        """(x0, x1, n, expansion) per blockMesh block."""
        out = []
        for x0, x1, sizes in self.iv:
            x = x0
            for ln, n, e in segments(sizes):
                out.append((x, x + ln, n, e))
                x += ln
            out[-1] = out[-1][:1] + (x1,) + out[-1][2:]
        return out


def axes_box(p):
    """x, y, z axes (mm) for a box silo with slot orifices."""
    L, T, H, D, W = p["L"], p["T"], p["H"], p["D"], p["W"]
    dx, rf, r = p["dx"], p["refine"], p["ratio"]
    X, Y, Z = Axis(), Axis(), Axis()
    dim = p["dim"]
    if p["orifice"] == "bottom":
        s = graded_sizes(L / 2 - D / 2, rf, dx, r)
        X.add(-L / 2, -D / 2, s[::-1])
        X.add(-D / 2, D / 2, uniform_sizes(D, rf))
        X.add(D / 2, L / 2, s)
        if p["outlet"] > 0:
            Z.add(-p["outlet"], 0, graded_sizes(p["outlet"], rf, dx, r)[::-1])
        Z.add(0, H, graded_sizes(H, rf, dx, r))
    else:
        zo = p["zo"]
        X.add(-L / 2, L / 2, graded_sizes(L, rf, dx, r)[::-1])
        if p["outlet"] > 0:
            X.add(L / 2, L / 2 + p["outlet"],
                  graded_sizes(p["outlet"], rf, dx, r))
        if zo > 0:
            Z.add(0, zo, graded_sizes(zo, rf, dx, r)[::-1])
        Z.add(zo, zo + D, uniform_sizes(D, rf))
        Z.add(zo + D, H, graded_sizes(H - zo - D, rf, dx, r))
    if dim == "2":
        Y.add(-T / 2, T / 2, [T])
    elif W < T * (1 - 1e-9):
        s = graded_sizes((T - W) / 2, rf, dx, r)
        Y.add(-T / 2, -W / 2, s[::-1])
        Y.add(-W / 2, W / 2, uniform_sizes(W, rf))
        Y.add(W / 2, T / 2, s)
    else:
        # across the thickness: refine-sized cells (at least 2)
        n = max(2, int(math.ceil(T / rf - 1e-9)))
        if n * 1.0 > 4 * T / dx and T > 4 * dx:
            n = max(2, int(math.ceil(T / dx)))
        Y.add(-T / 2, T / 2, [T / n] * n)
    return X, Y, Z


# ------------------------------------------------------------- blockMesh

def block_mesh_dict(p):
    """blockMeshDict text for box (3D/2D) or axisymmetric wedge."""
    dim = p["dim"]
    D, H = p["D"], p["H"]
    eps = 1e-9 * max(p["L"], H)
    if dim == "axi":
        R = p["L"] / 2
        rf, dx, r = p["refine"], p["dx"], p["ratio"]
        X, Z = Axis(), Axis()
        X.add(0, D / 2, uniform_sizes(D / 2, rf))
        X.add(D / 2, R, graded_sizes(R - D / 2, rf, dx, r))
        if p["outlet"] > 0:
            Z.add(-p["outlet"], 0,
                  graded_sizes(p["outlet"], rf, dx, r)[::-1])
        Z.add(0, H, graded_sizes(H, rf, dx, r))
        xr = X.blockruns()
        yr = [(-1, 1, 1, 1.0)]
        zr = Z.blockruns()
        a = math.radians(2.5)

        def coord(x, y, z):
            return (x * math.cos(a), y * x * math.sin(a), z)
    else:
        X, Y, Z = axes_box(p)
        xr, yr, zr = X.blockruns(), Y.blockruns(), Z.blockruns()

        def coord(x, y, z):
            return (x, y, z)
    xs = [xr[0][0]] + [b[1] for b in xr]
    ys = [yr[0][0]] + [b[1] for b in yr]
    zs = [zr[0][0]] + [b[1] for b in zr]
    verts, vid = [], {}

    def v(i, j, k):
        c = coord(xs[i], ys[j], zs[k])
        key = tuple(round(t / eps) for t in c)
        if key not in vid:
            vid[key] = len(verts)
            verts.append(c)
        return vid[key]

    blocks, patches = [], {"walls": [], "frontAndBack": [], "orifice": [],
                           "top": [], "front": [], "back": []}
    L, T = p["L"], p["T"]
    W, zo = p["W"], p["zo"]
    # the outlet column (siloMesh -outlet): beyond the silo (z < 0 below a
    # bottom orifice, x > L/2 beside a lateral one) only the blocks in
    # front of the orifice exist
    out = p["outlet"] > 0
    lat = p["orifice"] == "lateral"
    xc = [0.5 * (xs[i] + xs[i + 1]) for i in range(len(xr))]
    yc = [0.5 * (ys[j] + ys[j + 1]) for j in range(len(yr))]
    zc = [0.5 * (zs[k] + zs[k + 1]) for k in range(len(zr))]

    def column(i, j, k):
        """block (i, j, k) lies in the outlet column, outside the silo"""
        return out and (xc[i] > p["L"] / 2 if lat else zc[k] < 0)

    def exists(i, j, k):
        if not (0 <= i < len(xr) and 0 <= j < len(yr) and 0 <= k < len(zr)):
            return False
        if not column(i, j, k):
            return True
        if dim == "axi":
            return xc[i] < D / 2
        across = dim == "2" or abs(yc[j]) < W / 2
        if lat:
            return across and zo < zc[k] < zo + D
        return across and abs(xc[i]) < D / 2

    for k in range(len(zr)):
        for j in range(len(yr)):
            for i in range(len(xr)):
                if not exists(i, j, k):
                    continue
                h = [v(i, j, k), v(i + 1, j, k), v(i + 1, j + 1, k),
                     v(i, j + 1, k), v(i, j, k + 1), v(i + 1, j, k + 1),
                     v(i + 1, j + 1, k + 1), v(i, j + 1, k + 1)]
                n = (xr[i][2], yr[j][2], zr[k][2])
                g = (xr[i][3], yr[j][3], zr[k][3])
                blocks.append("hex (%s) (%d %d %d) simpleGrading (%.10g %.10g"
                              " %.10g)" % ((" ".join(map(str, h)),) + n + g))
                xm, ym, zm = xc[i], yc[j], zc[k]
                incol = column(i, j, k)
                faces = []
                if not exists(i - 1, j, k):
                    faces.append(("x0", (h[0], h[4], h[7], h[3])))
                if not exists(i + 1, j, k):
                    faces.append(("x1", (h[1], h[2], h[6], h[5])))
                if not exists(i, j - 1, k):
                    faces.append(("y0", (h[0], h[1], h[5], h[4])))
                if not exists(i, j + 1, k):
                    faces.append(("y1", (h[3], h[7], h[6], h[2])))
                if not exists(i, j, k - 1):
                    faces.append(("z0", (h[0], h[3], h[2], h[1])))
                if not exists(i, j, k + 1):
                    faces.append(("z1", (h[4], h[5], h[6], h[7])))
                for side, f in faces:
                    if len(set(f)) < 3:
                        continue      # collapsed face on the wedge axis
                    if dim in ("2", "axi") and side in ("y0", "y1"):
                        name = "front" if side == "y0" else "back"
                    elif incol:
                        name = "orifice"     # the outlet column's sides, end
                    elif side == "z1":
                        name = "top"
                    elif p["frontAndBack"] and side in ("y0", "y1"):
                        name = "frontAndBack"
                    elif p["orifice"] == "bottom" and side == "z0":
                        inside = abs(xm) < D / 2 if dim != "axi" \
                            else xm < D / 2
                        if dim == "3":
                            inside = inside and abs(ym) < W / 2
                        name = "orifice" if inside else "walls"
                    elif p["orifice"] == "lateral" and side == "x1":
                        inside = zo < zm < zo + D
                        if dim == "3":
                            inside = inside and abs(ym) < W / 2
                        name = "orifice" if inside else "walls"
                    else:
                        name = "walls"
                    patches[name].append(f)
    ptype = {"walls": "wall", "frontAndBack": "wall", "orifice": "patch",
             "top": "patch", "front": "empty" if dim == "2" else "wedge",
             "back": "empty" if dim == "2" else "wedge"}
    out = [FOAM_HEADER % ("dictionary", "system", "blockMeshDict"),
           "// generated by bin/siloMesh %s\n" % " ".join(sys.argv[1:]),
           "scale 0.001;   // mm -> m\n", "vertices\n("]
    out += ["    (%.12g %.12g %.12g)" % c for c in verts]
    out += [");\n", "blocks\n("]
    out += ["    " + b for b in blocks]
    out += [");\n", "edges\n(\n);\n", "boundary\n("]
    for name in ("walls", "frontAndBack", "orifice", "top", "front", "back"):
        if not patches[name]:
            continue
        out.append("    %s\n    {\n        type %s;\n        faces\n        ("
                   % (name, ptype[name]))
        out += ["            (%d %d %d %d)" % f for f in patches[name]]
        out.append("        );\n    }")
    out += [");\n", "mergePatchPairs\n(\n);\n"]
    return "\n".join(out) + "\n", len(blocks)


# ------------------------------------------------------------------ gmsh

def layers(sizes):
    """gmsh Layers{{1,...},{cumulative fractions}}."""
    tot = sum(sizes)
    c, acc = [], 0.0
    for s in sizes:
        acc += s
        c.append(acc / tot)
    c[-1] = 1.0
    return "Layers{{%s},{%s}}" % (",".join(["1"] * len(sizes)),
                                   ",".join("%.10g" % x for x in c))


def staircase(p):
    """Hexahedral approximation of a lateral disk: n rows of height h; row k
    spans 2*i[k] wall segments of developed width d each, the counts i[k]
    rounded from the circle's strip areas and d scaled so that the total is
    exactly pi D^2/4 (and the centroid is the disk's centre)."""
    D, rf = p["D"], p["refine"]
    r = D / 2
    n = max(2, uniform_count(D, rf))
    h = D / n

    def F(t):
        t = max(-r, min(r, t))
        return t * math.sqrt(max(r * r - t * t, 0.0)) + r * r * math.asin(t / r)
    rows = []
    for k in range(n):
        b = (F(-r + (k + 1) * h) - F(-r + k * h)) / (2 * h)   # half-width
        rows.append(max(1, int(round(b / rf))))
    d = math.pi * r * r / (2 * h * rf * sum(rows)) * rf
    return n, h, rows, d


def z_stages(p):
    """(z0, z1, sizes) stages of the vertical extrusion."""
    H, D, rf, dx, r = p["H"], p["D"], p["refine"], p["dx"], p["ratio"]
    if p["orifice"] == "bottom":
        return [(0.0, H, graded_sizes(H, rf, dx, r))]
    zo = p["zo"]
    st = []
    if zo > 0:
        st.append((0.0, zo, graded_sizes(zo, rf, dx, r)[::-1]))
    if p["type"] == "disk":
        n, h, rows, d = staircase(p)
        for k in range(n):
            st.append((zo + k * h, zo + (k + 1) * h, [h]))
        rf = h
    else:
        st.append((zo, zo + D, uniform_sizes(D, rf)))
    st.append((zo + D, H, graded_sizes(H - zo - D, rf, dx, r)))
    return st


GEO_HEAD = """// generated by bin/siloMesh %s
Mesh.MshFileVersion = 2.2;
Mesh.Binary = 0;
Mesh.ScalingFactor = 0.001;   // geometry in mm, mesh in m
Geometry.Tolerance = 1e-9;
"""


def geo_classify(p, ebig, orif_boxes):
    """Physical groups from the combined boundary and bounding boxes."""
    H = p["H"]
    e = 1e-3
    return """
bnd() = CombinedBoundary{ Volume{:}; };
For i In {0:#bnd()-1}
  bnd(i) = Abs(bnd(i));
EndFor
top() = Surface In BoundingBox{%(m)g, %(m)g, %(h0)g, %(M)g, %(M)g, %(h1)g};
cand() = {};
%(ob)s
notOrif() = bnd();
notOrif() -= cand();
orif() = bnd();
orif() -= notOrif();
walls() = bnd();
walls() -= top();
walls() -= orif();
Physical Surface("walls") = walls();
Physical Surface("orifice") = orif();
Physical Surface("top") = top();
Physical Volume("fluid") = Volume{:};
Printf("siloMesh: %%g boundary, %%g walls, %%g orifice, %%g top surfaces",
       #bnd(), #walls(), #orif(), #top());
""" % {"m": -ebig, "M": ebig, "h0": H - e, "h1": H + e,
       "ob": "\n".join("cand() += Surface In BoundingBox{%s};"
                        % ", ".join("%.9g" % x for x in b)
                        for b in orif_boxes)}


def geo_hex(p):
    """Built-in kernel: recombined floor extruded with Layers."""
    L, T, D, W = p["L"], p["T"], p["D"], p["W"]
    rf, dx, r = p["refine"], p["dx"], p["ratio"]
    cyl = p["shape"] == "cylinder"
    lat = p["orifice"] == "lateral"
    e = 1e-3
    s = [GEO_HEAD % " ".join(sys.argv[1:])]
    s.append("Mesh.Algorithm = 5;\nMesh.RecombinationAlgorithm = 1;\n"
             "Mesh.RecombineAll = 1;\n"
             "Mesh.MeshSizeFactor = 1.15;  // recombined quads come out ~15 % small\n"
             "Mesh.MeshSizeExtendFromBoundary = 0;\n"
             "Mesh.MeshSizeFromPoints = 0;\nMesh.MeshSizeFromCurvature = 0;\n")
    grow = max(r - 1.0, 0.05)
    dist = (dx - rf) / grow            # distance to grow from rf to dx
    box_structured = (not cyl) and p["type"] == "slot"
    if box_structured:
        # structured floor: x-lines by point extrusion, y by line extrusion
        X, Y, _ = axes_box(p)
        s.append("p0 = newp; Point(p0) = {%.12g, %.12g, 0};" %
                 (X.iv[0][0], Y.iv[0][0]))
        s.append("xl() = {}; pc = p0;")
        for x0, x1, sz in X.iv:
            s.append("ex() = Extrude{%.12g, 0, 0}{Point{pc}; %s;};"
                     % (x1 - x0, layers(sz)))
            s.append("xl() += ex(1); pc = ex(0);")
        s.append("fl() = {}; cur() = xl();")
        for y0, y1, sz in Y.iv:
            s.append("nxt() = {};")
            s.append("For i In {0:#cur()-1}")
            s.append("  ex() = Extrude{0, %.12g, 0}{Curve{cur(i)}; %s; "
                     "Recombine;};" % (y1 - y0, layers(sz)))
            s.append("  nxt() += ex(0); fl() += ex(1);")
            s.append("EndFor")
            s.append("cur() = nxt();")
        floor = "fl()"
    else:
        s.append("lc = %.9g;" % dx)
        R = L / 2
        pts = []
        if cyl:
            s.append("pc = newp; Point(pc) = {0, 0, 0};")
            # outer circle as transfinite arcs (known node counts: an even
            # number of boundary edges lets Blossom recombine to all quads)
            def outer_arcs(phi):
                """(a0, a1, n, progression) arcs in degrees, and the
                area-preserving radius Rp (the polygon through the boundary
                nodes encloses pi R^2, so the volume is exact)."""
                arcs = []
                if lat:
                    g, h = [], rf * r
                    while r > 1.0 and h < dx * (1 - 1e-9):
                        g.append(h)
                        h *= r
                    dl = math.degrees(sum(g) / R)
                    if phi + dl > 170.0:
                        g, dl = [], 0.0
                    arcs.append((-phi, phi, n0, 1.0))
                    a = phi
                    if g:
                        arcs.append((phi, phi + dl, len(g), r))
                        a = phi + dl
                    end = 360.0 - phi - dl
                    fill = [x for x in (90.0, 180.0, 270.0)
                            if a + 5 < x < end - 5]
                    for x in fill + [end]:
                        arcs.append((a, x, uniform_count(
                            math.radians(x - a) * R, dx), 1.0))
                        a = x
                    if g:
                        arcs.append((end, 360.0 - phi, len(g), 1.0 / r))
                else:
                    nq = uniform_count(math.pi * R / 2, dx)
                    arcs = [(q, q + 90.0, nq, 1.0) for q in (0, 90, 180, 270)]
                if sum(a[2] for a in arcs) % 2:
                    k = max(range(len(arcs)), key=lambda i: arcs[i][1] -
                            arcs[i][0] if arcs[i][3] == 1.0 else 0)
                    arcs[k] = arcs[k][:2] + (arcs[k][2] + 1,) + arcs[k][3:]
                ssin = 0.0
                for a0, a1, n, q in arcs:
                    w = [q ** k for k in range(n)]
                    ssin += sum(math.sin(math.radians(a1 - a0) * x / sum(w))
                                for x in w)
                return arcs, R * math.sqrt(2 * math.pi / ssin)

            stair = lat and p["type"] == "disk"
            if stair:
                nrow, hrow, rows, dseg = staircase(p)
                n0 = 2 * max(rows)
                Rp = R
                for it in range(4):
                    dth = 2 * math.asin(dseg / (2 * Rp))
                    phi = math.degrees(n0 / 2 * dth)
                    arcs, Rp = outer_arcs(phi)
                dth = 2 * math.asin(dseg / (2 * Rp))
                a0 = -phi
                arcs = [(a0 + j * math.degrees(dth),
                         a0 + (j + 1) * math.degrees(dth), 1, 1.0)
                        for j in range(n0)] + arcs[1:]
            elif lat:
                # W is the developed width along the wall: the n0 chords of
                # the orifice arc add up to W exactly (area D*W exact)
                n0 = uniform_count(W, rf)
                Rp = R
                for it in range(4):
                    phi = math.degrees(n0 * math.asin(W / (2 * n0 * Rp)))
                    arcs, Rp = outer_arcs(phi)
            else:
                arcs, Rp = outer_arcs(0.0)
            s.append("op() = {};")
            for a in arcs:
                s.append("p = newp; Point(p) = {%.12g, %.12g, 0}; op() += p;"
                         % (Rp * math.cos(math.radians(a[0])),
                            Rp * math.sin(math.radians(a[0]))))
            s.append("oc() = {};")
            for i, a in enumerate(arcs):
                s.append("c = newc; Circle(c) = {op(%d), pc, op(%d)}; "
                         "oc() += c;" % (i, (i + 1) % len(arcs)))
                s.append("Transfinite Curve{c} = %d Using Progression %.10g;"
                         % (a[2] + 1, a[3]))
            if stair:
                s.append("oarc() = {oc({0:%d})};" % (n0 - 1))
            elif lat:
                s.append("oarc() = {oc(0)};")
        else:
            s.append("op() = {};")
            cs = [(-L / 2, -T / 2), (L / 2, -T / 2), (L / 2, T / 2),
                  (-L / 2, T / 2)]
            for x, y in cs:
                s.append("p = newp; Point(p) = {%.12g, %.12g, 0}; op() += p;"
                         % (x, y))
            s.append("oc() = {};")
            s.append("For i In {0:#op()-1}")
            s.append("  c = newc; Line(c) = {op(i), op((i+1)%#op())};"
                     " oc() += c;")
            s.append("EndFor")
            s.append("Transfinite Curve{oc(0), oc(2)} = %d;"
                     % (uniform_count(L, dx) + 1))
            s.append("Transfinite Curve{oc(1), oc(3)} = %d;"
                     % (uniform_count(T, dx) + 1))
        s.append("lo = newll; Curve Loop(lo) = oc();")
        inner = None
        if not lat:
            if p["type"] == "disk":
                ni = uniform_count(math.pi * D / 4, rf)
                N = 4 * ni    # area-preserving polygon: area = pi D^2/4
                rr = D / 2 * math.sqrt(2 * math.pi / (N * math.sin(
                    2 * math.pi / N)))
                s.append("pc2 = newp; Point(pc2) = {0, 0, 0};")
                s.append("ip() = {};")
                for a in (0, 90, 180, 270):
                    s.append("p = newp; Point(p) = {%.12g, %.12g, 0}; "
                             "ip() += p;" % (rr * math.cos(math.radians(a)),
                                             rr * math.sin(math.radians(a))))
                s.append("ic() = {};")
                s.append("For i In {0:#ip()-1}")
                s.append("  c = newc; Circle(c) = {ip(i), pc2, "
                         "ip((i+1)%#ip())}; ic() += c;")
                s.append("EndFor")
                s.append("Transfinite Curve{ic()} = %d;" % (ni + 1))
            else:
                s.append("ip() = {};")
                for x, y in [(-D / 2, -W / 2), (D / 2, -W / 2),
                             (D / 2, W / 2), (-D / 2, W / 2)]:
                    s.append("p = newp; Point(p) = {%.12g, %.12g, 0}; "
                             "ip() += p;" % (x, y))
                s.append("ic() = {};")
                s.append("For i In {0:#ip()-1}")
                s.append("  c = newc; Line(c) = {ip(i), ip((i+1)%#ip())};"
                         " ic() += c;")
                s.append("EndFor")
                s.append("Transfinite Curve{ic(0), ic(2)} = %d;"
                         % (uniform_count(D, rf) + 1))
                s.append("Transfinite Curve{ic(1), ic(3)} = %d;"
                         % (uniform_count(W, rf) + 1))
            s.append("li = newll; Curve Loop(li) = ic();")
            s.append("si = news; Plane Surface(si) = {li};")
            if p["type"] == "slot":
                s.append("Transfinite Surface{si};")
            s.append("so = news; Plane Surface(so) = {lo, li};")
            s.append("fl() = {si, so};")
            dcurves = "ic()"
            inner = True
        else:
            s.append("so = news; Plane Surface(so) = {lo};")
            s.append("fl() = {so};")
            dcurves = "oarc()"
        # size field: rf on/inside the orifice, growing to dx
        s.append("Field[1] = Distance;\nField[1].CurvesList = {%s};\n"
                 "Field[1].NumPointsPerCurve = 200;" % dcurves)
        s.append("Field[2] = Threshold;\nField[2].InField = 1;\n"
                 "Field[2].SizeMin = %.9g;\nField[2].SizeMax = %.9g;\n"
                 "Field[2].DistMin = 0;\nField[2].DistMax = %.9g;"
                 % (rf, dx, dist))
        fields = [2]
        if inner:
            hw = D / 2
            hy = (D if p["type"] == "disk" else W) / 2
            s.append("Field[3] = Box;\nField[3].VIn = %.9g;\n"
                     "Field[3].VOut = %.9g;\nField[3].XMin = %.9g;\n"
                     "Field[3].XMax = %.9g;\nField[3].YMin = %.9g;\n"
                     "Field[3].YMax = %.9g;\nField[3].ZMin = -1;\n"
                     "Field[3].ZMax = 1;" % (rf, dx, -hw, hw, -hy, hy))
            fields.append(3)
        s.append("Field[9] = Min;\nField[9].FieldsList = {%s};\n"
                 "Background Field = 9;" % ",".join(map(str, fields)))
        floor = "fl()"
    # vertical extrusion in stages
    cur = floor
    for k, (z0, z1, sz) in enumerate(z_stages(p)):
        s.append("st() = %s; nst() = {};" % cur)
        s.append("For i In {0:#st()-1}")
        s.append("  ex() = Extrude{0, 0, %.12g}{Surface{st(i)}; %s; "
                 "Recombine;};" % (z1 - z0, layers(sz)))
        s.append("  nst() += ex(0);")
        s.append("EndFor")
        cur = "nst()"
    big = 2 * max(L, T, p["H"])
    if p["orifice"] == "bottom":
        hx = D / 2 * (1.1 if p["type"] == "disk" else 1.0)
        hy = D / 2 * 1.1 if p["type"] == "disk" else W / 2
        ob = (-hx - e, -hy - e, -e, hx + e, hy + e, e)
    else:
        zo = p["zo"]
        if cyl and p["type"] == "disk":
            ob = []
            for k, ik in enumerate(rows):
                yb = Rp * math.sin((ik + 0.5) * dth)
                ob.append((Rp * math.cos((max(rows) + 0.5) * dth), -yb,
                           zo + k * hrow - e, big, yb,
                           zo + (k + 1) * hrow + e))
        elif cyl:
            xmin = math.sqrt((L / 2) ** 2 - (W / 2) ** 2) - e
        else:
            xmin = L / 2 - e
        if not (cyl and p["type"] == "disk"):
            m = 0.01 * W + e   # the area-preserving radius is ~0.2 % > R
            ob = (xmin, -W / 2 - m, zo - e, big, W / 2 + m, zo + D + e)
    hout = p["outlet"]
    if hout > 0:
        # the outlet column: the orifice's own faces (those in its box)
        # extruded out of the silo, down below a bottom orifice, along +x
        # beside a lateral slot (whose box already reaches beyond the
        # wall), so the orifice plane becomes interior
        bottom = p["orifice"] == "bottom"
        s.append("of() = Surface In BoundingBox{%s};"
                 % ", ".join("%.9g" % x for x in ob))
        s.append("For i In {0:#of()-1}")
        s.append("  ex() = Extrude{%.12g, 0, %.12g}{Surface{of(i)}; %s; "
                 "Recombine;};" % (0 if bottom else hout,
                                   -hout if bottom else 0,
                                   layers(graded_sizes(hout, rf, dx, r))))
        s.append("EndFor")
        if bottom:
            ob = ob[:2] + (-hout - e,) + ob[3:]
    s.append(geo_classify(p, big, ob if isinstance(ob, list) else [ob]))
    return "\n".join(s) + "\n"


def uniform_count(length, h):
    return max(1, int(math.ceil(length / h - 1e-9)))


def geo_tet(p):
    """OpenCASCADE kernel, orifice imprinted in the wall, tetrahedra."""
    L, T, H, D, W = p["L"], p["T"], p["H"], p["D"], p["W"]
    rf, dx, r = p["refine"], p["dx"], p["ratio"]
    cyl = p["shape"] == "cylinder"
    lat = p["orifice"] == "lateral"
    R = L / 2
    e = 1e-3
    s = [GEO_HEAD % " ".join(sys.argv[1:])]
    s.append('SetFactory("OpenCASCADE");')
    s.append("Mesh.Algorithm = 6;\nMesh.Algorithm3D = 1;\n"
             "Mesh.Optimize = 1;\nMesh.OptimizeNetgen = 0;\n"
             "Mesh.MeshSizeExtendFromBoundary = 0;\n"
             "Mesh.MeshSizeFromPoints = 0;\nMesh.MeshSizeFromCurvature = 0;")
    if cyl:
        s.append("Cylinder(1) = {0, 0, 0, 0, 0, %.12g, %.12g};" % (H, R))
    else:
        s.append("Box(1) = {%.12g, %.12g, 0, %.12g, %.12g, %.12g};"
                 % (-L / 2, -T / 2, L, T, H))
    zo = p["zo"]
    if not lat:
        if p["type"] == "disk":
            s.append("Disk(100) = {0, 0, 0, %.12g};" % (D / 2))
        else:
            s.append("Rectangle(100) = {%.12g, %.12g, 0, %.12g, %.12g};"
                     % (-D / 2, -W / 2, D, W))
        s.append("tool() = {100};")
    elif cyl:
        x0 = math.sqrt(R * R - (W / 2) ** 2) - 1.0
        if p["type"] == "disk":
            s.append("Cylinder(2) = {%.12g, 0, %.12g, %.12g, 0, 0, %.12g};"
                     % (x0, zo + D / 2, R + 2 - x0, D / 2))
        else:
            c = 2 * R * math.sin(W / (2 * R))   # developed width W
            s.append("Box(2) = {%.12g, %.12g, %.12g, %.12g, %.12g, %.12g};"
                     % (x0, -c / 2, zo, R + 2 - x0, c, D))
        s.append("wall() = Surface In BoundingBox{%.9g, %.9g, %.9g, %.9g, "
                 "%.9g, %.9g};" % (-R - 1, -R - 1, -1, R + 1, R + 1, H + 1))
        s.append("tool() = BooleanIntersection{ Surface{1}; }"
                 "{ Volume{2}; Delete; };")
    else:
        if p["type"] == "disk":
            s.append("Disk(100) = {0, 0, 0, %.12g};" % (D / 2))
            s.append("Rotate{{0, 1, 0}, {0, 0, 0}, Pi/2}{ Surface{100}; }")
            s.append("Translate{%.12g, 0, %.12g}{ Surface{100}; }"
                     % (L / 2, zo + D / 2))
        else:
            s.append("Rectangle(100) = {%.12g, %.12g, 0, %.12g, %.12g};"
                     % (-D / 2, -W / 2, D, W))
            s.append("Rotate{{0, 1, 0}, {0, 0, 0}, Pi/2}{ Surface{100}; }")
            s.append("Translate{%.12g, 0, %.12g}{ Surface{100}; }"
                     % (L / 2, zo + D / 2))
        s.append("tool() = {100};")
    s.append("BooleanFragments{ Volume{1}; Delete; }{ Surface{tool()}; "
             "Delete; }")
    grow = max(r - 1.0, 0.05)
    s.append("oc() = Boundary{ Surface{tool()}; };")
    s.append("Field[1] = Distance;\nField[1].CurvesList = {oc()};\n"
             "Field[1].NumPointsPerCurve = 200;")
    s.append("Field[2] = Threshold;\nField[2].InField = 1;\n"
             "Field[2].SizeMin = %.9g;\nField[2].SizeMax = %.9g;\n"
             "Field[2].DistMin = 0;\nField[2].DistMax = %.9g;"
             % (rf, dx, (dx - rf) / grow))
    s.append("Background Field = 2;")
    big = 2 * max(L, T, H)
    if not lat:
        hx = D / 2
        hy = (D if p["type"] == "disk" else W) / 2
        ob = (-hx - e, -hy - e, -e, hx + e, hy + e, e)
    else:
        xmin = (math.sqrt(R * R - (W / 2) ** 2) if cyl else L / 2) - 0.01
        ob = (xmin, -W / 2 - 0.01, zo - 0.01, big, W / 2 + 0.01,
              zo + D + 0.01)
    s.append(geo_classify(p, big, ob if isinstance(ob, list) else [ob]))
    return "\n".join(s) + "\n"


# ------------------------------------------------------------- OpenFOAM

FOAM_HEADER = """/*--------------------------------*- C++ -*----------------------------------*\\
  =========                 |
  \\\\      /  F ield         | OpenFOAM: The Open Source CFD Toolbox
   \\\\    /   O peration     | Version:  v1912
    \\\\  /    A nd           | Website:  www.openfoam.com
     \\\\/     M anipulation  |
\\*---------------------------------------------------------------------------*/
FoamFile
{
    version     2.0;
    format      ascii;
    class       %s;
    location    "%s";
    object      %s;
}
// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //
"""

CONTROL_DICT = """
application     granularDarcyFoam;
startFrom       startTime;
startTime       0;
stopAt          endTime;
endTime         1;
deltaT          1e-4;
writeControl    adjustableRunTime;
writeInterval   0.1;
writeFormat     ascii;
writePrecision  10;
writeCompression off;
timeFormat      general;
timePrecision   6;
runTimeModifiable true;
"""

FV_SCHEMES = """
ddtSchemes { default Euler; }
gradSchemes { default Gauss linear; }
divSchemes { default none; }
laplacianSchemes { default Gauss linear corrected; }
interpolationSchemes { default linear; }
snGradSchemes { default corrected; }
"""

FV_SOLUTION = """
solvers
{
}
"""


def run(cmd, log, cwd):
    with open(os.path.join(cwd, log), "w") as f:
        f.write("# " + " ".join(cmd) + "\n")
        f.flush()
        r = subprocess.run(cmd, cwd=cwd, stdout=f, stderr=subprocess.STDOUT)
    with open(os.path.join(cwd, log)) as f:
        text = f.read()
    return r.returncode, text


def fix_boundary(case, p):
    """Set patch types (walls: wall, front/back: empty or wedge) and drop an
    empty defaultFaces patch left by gmshToFoam."""
    fn = os.path.join(case, "constant", "polyMesh", "boundary")
    with open(fn) as f:
        text = f.read()
    body = text[text.index("FoamFile"):]
    body = body[body.index("}") + 1:]
    ents = re.findall(r"(\w+)\s*\{([^}]*)\}", body)
    patches = []
    for name, content in ents:
        nf = int(re.search(r"nFaces\s+(\d+)", content).group(1))
        sf = int(re.search(r"startFace\s+(\d+)", content).group(1))
        if name == "defaultFaces":
            if nf:
                raise RuntimeError("%d boundary faces belong to no patch "
                                   "(defaultFaces)" % nf)
            continue
        patches.append((name, nf, sf))
    types = {"walls": "wall", "frontAndBack": "wall", "orifice": "patch",
             "top": "patch",
             "front": "empty" if p["dim"] == "2" else "wedge",
             "back": "empty" if p["dim"] == "2" else "wedge"}
    out = [FOAM_HEADER % ("polyBoundaryMesh", "constant/polyMesh",
                          "boundary"), "%d\n(" % len(patches)]
    for name, nf, sf in patches:
        t = types.get(name, "patch")
        grp = "" if t == "patch" else \
            "        inGroups        1(%s);\n" % t
        if name == "orifice" and p["outlet"] > 0:
            # the solver's orifice-area check knows the column by its group
            grp = "        inGroups        1(outletColumn);\n"
        out.append("    %s\n    {\n        type            %s;\n%s"
                   "        nFaces          %d;\n        startFace       %d;"
                   "\n    }" % (name, t, grp, nf, sf))
    out.append(")\n")
    with open(fn, "w") as f:
        f.write("\n".join(out))
    return patches


def orifice_area(case):
    """Orifice patch area [m^2] from an ASCII polyMesh (None if binary)."""
    try:
        return polymesh.patch_area(case, "orifice")
    except Exception:
        return None


def analytic_orifice_area(p):
    """Analytic area [mm^2] of the orifice patch (wedge: of the 5-degree
    wedge; with -outlet: the outlet column's sides and end)."""
    D, W, h = p["D"], p["W"], p["outlet"]
    if p["dim"] == "axi":
        a = math.radians(2.5)
        return (D / 2) ** 2 * math.sin(a) * math.cos(a) \
            + 2 * D / 2 * math.sin(a) * h
    if p["dim"] == "2":
        return (D + 2 * h) * p["T"]
    if p["type"] == "disk":
        return math.pi * D * D / 4 + math.pi * D * h
    return D * W + 2 * (D + W) * h


def check_report(text):
    g = {}
    m = re.search(r"^\s*cells:\s+(\d+)", text, re.M)
    g["cells"] = int(m.group(1)) if m else None
    m = re.search(r"^\s*hexahedra:\s+(\d+)", text, re.M)
    g["hex"] = int(m.group(1)) if m else 0
    m = re.search(r"non-orthogonality Max:\s+([\d.eE+-]+)", text)
    g["nonOrth"] = float(m.group(1)) if m else float("nan")
    m = re.search(r"Max skewness = ([\d.eE+-]+)", text)
    g["skew"] = float(m.group(1)) if m else float("nan")
    m = re.search(r"Total volume = ([\d.eE+-]+?)\.?\s", text)
    g["volume"] = float(m.group(1)) if m else float("nan")
    m = re.search(r"Max aspect ratio = ([\d.eE+-]+)", text)
    g["aspect"] = float(m.group(1)) if m else float("nan")
    g["ok"] = "Mesh OK." in text
    m = re.search(r"Failed (\d+) mesh checks", text)
    g["failed"] = int(m.group(1)) if m else 0
    return g


def main(argv=None):
    """siloMesh's command line: argv without the program name (default
    sys.argv[1:]); returns 0 or exits with siloMesh's error status."""
    try:
        p = validate(parse_args(sys.argv[1:] if argv is None else argv))
    except ParamError as err:
        die(str(err), 2)
    case = os.path.abspath(p["case"])
    if not os.path.isdir(case):
        die("-case %s: no such directory" % p["case"], 2)
    for d in ("system", "constant"):
        os.makedirs(os.path.join(case, d), exist_ok=True)
    cd = os.path.join(case, "system", "controlDict")
    if not os.path.exists(cd):
        with open(cd, "w") as f:
            f.write(FOAM_HEADER % ("dictionary", "system", "controlDict")
                    + CONTROL_DICT)
        print("siloMesh: wrote a minimal system/controlDict")
    for name, body in (("fvSchemes", FV_SCHEMES), ("fvSolution", FV_SOLUTION)):
        fn = os.path.join(case, "system", name)
        if not os.path.exists(fn):
            with open(fn, "w") as f:
                f.write(FOAM_HEADER % ("dictionary", "system", name) + body)
    pm = os.path.join(case, "constant", "polyMesh")
    if os.path.isdir(pm):
        shutil.rmtree(pm)      # no stale cellZones/sets from an older mesh
    t0 = time.time()
    if p["mesher"] == "blockMesh":
        route = "blockMesh" + {"3": "", "2": " (2D planar)",
                               "axi": " (axisymmetric wedge)"}[p["dim"]]
        text, nb = block_mesh_dict(p)
        with open(os.path.join(case, "system", "blockMeshDict"), "w") as f:
            f.write(text)
        rc, log = run(["blockMesh"], "log.siloMesh.blockMesh", case)
        if rc != 0:
            die("blockMesh failed, see %s/log.siloMesh.blockMesh" % case)
        fix_boundary(case, p)
    else:
        tet = p["tet"] or (p["orifice"] == "lateral" and p["type"] == "disk"
                           and p["shape"] == "box")
        if tet and not p["tet"]:
            print("siloMesh: lateral disk on a box wall: using tetrahedra "
                  "(OpenCASCADE)")
        route = "gmsh " + ("tetrahedra" if tet else "extruded hexahedra")
        geo = geo_tet(p) if tet else geo_hex(p)
        with open(os.path.join(case, "silo.geo"), "w") as f:
            f.write(geo)
        cmd = ["gmsh", "-3", "silo.geo", "-o", "silo.msh", "-nt", "2"]
        rc, log = run(cmd, "log.siloMesh.gmsh", case)
        errs = [ln for ln in log.splitlines() if ln.startswith("Error")]
        if rc != 0 or errs or not os.path.exists(
                os.path.join(case, "silo.msh")):
            die("gmsh failed (%s), see %s/log.siloMesh.gmsh"
                % (errs[0] if errs else "rc %d" % rc, case))
        rc, log = run(["gmshToFoam", "silo.msh"], "log.siloMesh.gmshToFoam",
                      case)
        if rc != 0:
            die("gmshToFoam failed, see %s/log.siloMesh.gmshToFoam" % case)
        try:
            fix_boundary(case, p)
        except RuntimeError as err:
            die("gmshToFoam: %s; see %s/silo.geo" % (err, case))
    tmesh = time.time() - t0
    print("siloMesh: %s, %s silo L=%g%s H=%g, %s %s orifice D=%g%s%s, "
          "dx=%g refine=%g mm"
          % (route, p["shape"], p["L"],
             " T=%g" % p["T"] if p["shape"] == "box" else "", p["H"],
             p["orifice"], p["type"], p["D"],
             " W=%g" % p["W"] if p["type"] == "slot" else "",
             " zo=%g" % p["zo"] if p["orifice"] == "lateral" else "",
             p["dx"], p["refine"]))
    if p["noCheck"]:
        print("siloMesh: mesh written in %.1f s (checkMesh skipped)" % tmesh)
        return 0
    rc, log = run(["checkMesh"], "log.siloMesh.checkMesh", case)
    g = check_report(log)
    tall = time.time() - t0
    a = orifice_area(case)
    aa = analytic_orifice_area(p)
    hexpc = 100.0 * g["hex"] / g["cells"] if g["cells"] else 0.0
    print("  cells            %s (%.1f %% hexahedra)" % (g["cells"], hexpc))
    print("  max non-ortho    %.2f deg" % g["nonOrth"])
    print("  max skewness     %.3f" % g["skew"])
    print("  max aspect ratio %.1f" % g["aspect"])
    print("  total volume     %.6g m^3" % g["volume"])
    if a is not None:
        print("  orifice area     %.6g mm^2 (analytic %.6g, %+.3f %%)%s"
              % (a * 1e6, aa, 100.0 * (a * 1e6 - aa) / aa,
                 " (outlet column)" if p["outlet"] > 0 else ""))
    print("  time             %.1f s mesh, %.1f s with checkMesh"
          % (tmesh, tall))
    if rc != 0 or not g["ok"]:
        print("  checkMesh        FAILED (%d checks), see %s/"
              "log.siloMesh.checkMesh" % (g["failed"], case))
        die("checkMesh failed")
    print("  checkMesh        Mesh OK.")
    return 0

