"""gdf.mesh.options: siloMesh's command line: the usage text, the options
with their defaults, and the validation common to every shape (the shape's
own rules are in its class, gdf.mesh.shapes)."""
from .. import cli
from .shapes import SHAPES
from .shapes.base import ParamError

USAGE = """\
Usage: siloMesh [OPTIONS]     (run inside an OpenFOAM case, or use -case DIR)

Parametric silo mesh, inputs in mm, mesh written in metres to
constant/polyMesh.  Floor at z = 0, gravity along -z, the silo axis is the z
axis, lateral orifices sit on the +x wall.  Patches: walls (wall),
orifice (patch), top (patch), and front/back (empty or wedge) in 2D/axi.

Geometry
  -shape @shapes@
@titles@
  -L <mm>               silo width: diameter, or a box's width (x)
                        [@L@]
  -T <mm>               box thickness (y)                  [= L]
  -H <mm>               height                             [@H@]
  -orifice bottom|lateral                                  [bottom]
  -type disk|slot       disk of diameter D, or rectangle D x W
                                          [disk cyl, slot box]
  -D <mm>               orifice diameter, slot length (bottom, along x)
                        or slot height (lateral)           [10]
  -W <mm>               slot width (along y)  [box: T; cylinder: D]
  -zo <mm>              lateral orifice bottom edge above the floor [20]
@options@Mesh
  -dx <mm>              base cell size                     [3]
  -refine <mm>          cell size at the orifice           [dx/2]
  -ratio <r>            max cell-to-cell growth ratio      [1.2]
  -mesher gmsh|blockMesh  [3D: gmsh; 2D/axi: blockMesh where the shape
                        has blocks, else gmsh]
  -dim 3|2|axi          3D, planar 2D slice (x-z plane, one cell in y,
                        front/back empty; box) or 5-degree axisymmetric
                        wedge about z (cylinder or hopper, centred bottom
                        disk)                              [3]
                        2D/axi with blockMesh: structured and orthogonal,
                        refine in whole rows and columns (the floor's and
                        the orifice's); with gmsh: quads of size refine at
                        the orifice and its lip only, growing at -ratio to
                        dx (the wedge made by extrudeMesh)
  -thickness <mm>       2D slice thickness (y)             [dx]
  -outlet <mm>          an outlet column: the orifice's cross-section
                        extruded this deep out of the silo (down below a
                        bottom orifice, along +x beside a lateral slot);
                        its sides and end are the patch orifice (group
                        outletColumn, open to the room), the orifice plane
                        is interior, so the grains fall out through it
                        and the gas leaves through the falling jet; not
                        with -tet or a lateral disk        [0: none]
  -rim <mm>             a grain-free rim inside the orifice edge, this
                        wide: its faces are the patch orificeRim, which
                        lets the gas out but not the grains (Beverloo's
                        empty annulus, k d/2: siloCase -emptyAnnulus);
                        the axi wedge with blockMesh       [0: none]
  -tet                  gmsh: tetrahedra (OpenCASCADE, true round/curved
                        orifice edges) instead of extruded hexahedra
  -frontAndBack         3D box (gmsh or blockMesh): the y = +-T/2 walls
                        become their own wall patch frontAndBack (for a
                        friction wall condition such as granularFrictionWall)
  -case <dir>           case directory                     [.]
  -noCheck              skip checkMesh (not recommended)
  -help                 this text

Examples
  siloMesh -shape cylinder -L 60 -D 10                      # Table I, bottom
  siloMesh -L 40 -orifice lateral -type slot -D 10 -W 10 -zo 20
  siloMesh -shape box -L 60 -T 3.5 -H 500 -D 10 -mesher blockMesh
  siloMesh -shape box -L 60 -H 500 -D 10 -dim 2 -dx 1
  siloMesh -shape cylinder -L 40 -D 10 -dim axi -dx 1
  siloMesh -L 60 -H 150 -D 10 -dim axi -dx 2 -refine 0.5 -mesher gmsh

Orifice shapes on the hexahedral routes: circles are polygons through the
boundary nodes with an area-preserving radius (floor and wall areas exact);
a lateral slot's W on a cylinder is its width developed along the wall
(area exactly D*W); a lateral disk on a cylinder is a staircase of wall
faces, rows of height ~refine, with area exactly pi D^2/4 and the disk's
centroid.  -tet imprints the true shape (area within ~1-2 %).

Files left in the case: system/blockMeshDict or silo.geo/silo.msh (and
system/extrudeMeshDict for a gmsh wedge), log.siloMesh.* (mesher and
checkMesh output).  Exit status non-zero on
invalid parameters or failed checkMesh.
"""

USAGE = USAGE.replace("@shapes@", "|".join(SHAPES) + "   [cylinder]").replace(
    "@titles@", "\n".join("    %-18s  %s" % (n, s.title)
                          for n, s in SHAPES.items())).replace(
    "@L@", ", ".join("%s %g" % (n, s.L) for n, s in SHAPES.items())).replace(
    "@H@", ", ".join("%s %g" % (n, s.H) for n, s in SHAPES.items())).replace(
    "@options@", "".join("  -%-20s %s\n" % ("%s <%s>" % (k, o[2]), o[3])
                         for s in SHAPES.values()
                         for k, o in s.options.items()))

OPTS = {  # name: (type, default)
    "shape": (str, "cylinder"), "L": (float, None), "T": (float, None),
    "H": (float, None), "orifice": (str, "bottom"), "type": (str, None),
    "D": (float, 10.0), "W": (float, None), "zo": (float, 20.0),
    "dx": (float, 3.0), "refine": (float, None), "ratio": (float, 1.2),
    "mesher": (str, None), "dim": (str, "3"), "thickness": (float, None),
    "outlet": (float, 0.0), "rim": (float, 0.0), "case": (str, "."),
}
# each shape's own options (Shape.options: name -> (type, default, unit,
# help)), refused with any other shape
SHAPE_OPTS = {k: n for n, s in SHAPES.items() for k in s.options}
OPTS.update({k: (o[0], None) for s in SHAPES.values()
             for k, o in s.options.items()})
FLAGS = ("tet", "noCheck", "frontAndBack")
MESHERS = ("gmsh", "blockMesh")
DIMS = ("3", "2", "axi")


def parse_args(argv):
    try:
        return cli.parse(argv, OPTS, FLAGS, USAGE)[0]
    except cli.UsageError as err:
        raise ParamError(str(err))


def choose(p, key, valid):
    if p[key] not in valid:
        raise ParamError("-%s '%s' unknown; valid: %s"
                         % (key, p[key], " | ".join(valid)))


def shapes_for(dim):
    return "|".join(n for n, s in SHAPES.items() if dim in s.dims)


def validate(p):
    """Fill defaults and check ranges; returns the parameter dict."""
    choose(p, "shape", tuple(SHAPES))
    choose(p, "orifice", ("bottom", "lateral"))
    if p["mesher"] is not None:
        choose(p, "mesher", MESHERS)
    choose(p, "dim", DIMS)
    shape = SHAPES[p["shape"]]
    for k, owner in SHAPE_OPTS.items():
        if p[k] is not None and owner != shape.name:
            raise ParamError("-%s is for -shape %s" % (k, owner))
    shape.defaults(p)
    choose(p, "type", ("disk", "slot"))
    if p["refine"] is None:
        p["refine"] = p["dx"] / 2.0
    L, T, H = p["L"], p["T"], p["H"]
    for k in ("L", "H", "D", "dx", "refine"):
        if not p[k] > 0:
            raise ParamError("-%s %g: must be > 0" % (k, p[k]))
    if not shape.thickness and p["T"] != p["L"]:
        raise ParamError("-T is for box silos only (%s diameter is -L)"
                         % shape.name)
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
        if dim not in shape.dims:
            raise ParamError("-dim 2 needs -shape %s (planar x-z slice)"
                             % shapes_for("2"))
        if p["type"] != "slot":
            raise ParamError("-dim 2: -type must be slot (orifice D wide)")
        if p["thickness"] is None:
            p["thickness"] = p["dx"]
        p["T"] = p["thickness"]
        p["W"] = p["T"]
    elif dim == "axi":
        if dim not in shape.dims or p["orifice"] != "bottom" \
                or p["type"] != "disk":
            raise ParamError("-dim axi needs -shape %s -orifice bottom "
                             "-type disk (centred bottom disk)"
                             % shapes_for("axi"))
    if p["thickness"] is not None and dim != "2":
        raise ParamError("-thickness is for -dim 2 only")
    if p["outlet"] < 0:
        raise ParamError("-outlet %g: valid range >= 0 (0: none)"
                         % p["outlet"])

    if not 0 <= p["rim"] < p["D"] / 2:
        raise ParamError("-rim %g: valid range [0, D/2) = [0, %g) (0: none)"
                         % (p["rim"], p["D"] / 2))

    if p["W"] is None:
        p["W"] = shape.default_W(p)
    if p["type"] == "disk":
        p["W"] = p["D"]
    if not p["W"] > 0:
        raise ParamError("-W %g: must be > 0" % p["W"])

    # does the orifice fit?
    if p["orifice"] == "lateral":
        zo, D = p["zo"], p["D"]
        if zo < 0:
            raise ParamError("-zo %g: valid range [0, H - D) = [0, %g)"
                             % (zo, H - D))
        if not zo + D < H:
            raise ParamError("-zo %g -D %g: orifice top zo + D = %g must be "
                             "below the top H = %g" % (zo, D, zo + D, H))
    shape.validate(p)

    if p["mesher"] is None:
        p["mesher"] = shape.default_mesher(p)
    err = shape.mesher_error(p)
    if err:
        raise ParamError(err)
    if p["tet"] and (p["mesher"] != "gmsh" or dim != "3"):
        raise ParamError("-tet needs -mesher gmsh and -dim 3")
    if p["frontAndBack"] and not (shape.thickness and dim == "3"):
        raise ParamError("-frontAndBack needs a 3D box (-shape %s): its y = "
                         "+-T/2 walls become the wall patch frontAndBack"
                         % "|".join(n for n, s in SHAPES.items()
                                    if s.thickness))
    if p["rim"] > 0 and not (dim == "axi" and p["mesher"] == "blockMesh"
                             and p["outlet"] == 0):
        raise ParamError("-rim: the grain-free rim is built for the axi "
                         "wedge with -mesher blockMesh and no -outlet only "
                         "(got -dim %s -mesher %s%s)"
                         % (dim, p["mesher"], " -outlet %g" % p["outlet"]
                            if p["outlet"] > 0 else ""))
    if p["outlet"] > 0:
        if p["tet"] or (p["orifice"] == "lateral" and p["type"] == "disk"
                        and dim == "3"):
            raise ParamError("-outlet: not for -tet meshes or lateral disks "
                             "(their orifice faces are not planar); valid "
                             "with bottom orifices and lateral slots")
    return p
