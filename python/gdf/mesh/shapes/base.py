"""gdf.mesh.shapes.base: what a silo shape is to the mesher and to siloCase.

A shape is one class (a subclass of Shape, registered in
gdf.mesh.shapes.SHAPES under its -shape keyword).  The class holds
everything that depends on the silo's form:

    validation      defaults(p), validate(p): its defaults and the rules
                    its orifice must obey (messages name the option)
    gmsh            no_hex(p): why the extruded hexahedra cannot mesh it
                    (then tetrahedra); hex_floor(p, s) and z_stages(p, ctx):
                    the floor mesh
                    and the vertical extrusion of the hexahedral route
                    (hex_map(p) maps the extruded points afterwards, for
                    shapes that are not prisms); tet_solid(p, s): the solid
                    and its orifice imprint for -tet; section(p): the x-z
                    section meshed in 2D for the axi wedge and the 2D slice
    blockMesh       block_axes(p): breakpoints, cell sizes and the vertex
                    map, where the shape has blockMesh blocks
    orifice patch   in_orifice(p, x, y, z) (blockMesh faces and outlet
                    column blocks), hex_orifice_boxes(p, ctx, big) and
                    tet_orifice_boxes(p, big) (gmsh bounding boxes)
    analytics       S0(p), perimeter(p), cross_section(p), volume(p),
                    centre(p), mesh_orifice_area(p), mesh_volume(p)
    siloCase        preset(p) (the nearest Table I row of the analytical
                    block), case_entries(p) (its siloParameters lines)

p is siloMesh's parameter dict (lengths in mm) after validation.  The
writers in gdf.mesh.gmsh and gdf.mesh.blockmesh call these methods and hold
nothing shape-specific.
"""
import math

WEDGE = math.radians(2.5)    # half-angle of the axisymmetric wedge


class ParamError(Exception):
    """Invalid siloMesh parameters: the message names the option and its
    valid range."""


class Shape:
    name = None               # the -shape keyword
    title = ""                # one line for siloMesh -help
    L = None                  # default -L [mm]
    H = None                  # default -H [mm]
    dims = ("3",)             # the -dim values it can be meshed in
    blockmesh = ()            # the -dim values blockMesh can mesh
    orifices = ("bottom", "lateral")
    types = ("disk", "slot")
    options = {}              # its own siloMesh options: name -> (type,
                              # default, unit, help); the default is filled
                              # by defaults()
    thickness = False         # has a thickness -T of its own (else T = L)

    # ----------------------------------------------------------- validation

    def defaults(self, p):
        """Fill the shape's defaults (L, H, T, type) in p."""
        if p["L"] is None:
            p["L"] = self.L
        if p["H"] is None:
            p["H"] = self.H
        if p["T"] is None:
            p["T"] = p["L"]
        if p["type"] is None:
            p["type"] = self.types[0]
        for k, o in self.options.items():
            if p[k] is None:
                p[k] = o[1]

    def validate(self, p):
        """Shape-specific checks, after the common ones (ranges of L, H, D,
        dx, refine, ratio, zo) and after W's default; may clamp W."""
        raise NotImplementedError

    def default_W(self, p):
        """-W when not given (a disk's W is always D)."""
        return p["D"]

    def mesher_error(self, p):
        """Why p["mesher"] cannot mesh this silo ('' if it can)."""
        if p["mesher"] == "blockMesh" and p["dim"] not in self.blockmesh:
            if p["dim"] == "3":
                return ("-mesher blockMesh (3D) needs -shape box -type "
                        "slot; use -mesher gmsh otherwise")
            return ("-mesher blockMesh: no blocks for a %s silo in -dim %s;"
                    " use -mesher gmsh" % (self.name, p["dim"]))
        return ""

    def default_mesher(self, p):
        """gmsh in 3D; in 2D/axi blockMesh where the shape has blocks."""
        if p["dim"] != "3" and p["dim"] in self.blockmesh:
            return "blockMesh"
        return "gmsh"

    def no_hex(self, p):
        """Why gmsh's extruded hexahedra cannot mesh this silo ('' if they
        can; else the gmsh route takes tetrahedra)."""
        return ""

    # ---------------------------------------------------------- analytics

    def S0(self, p):
        """Orifice area of the silo [mm^2]."""
        D, W = p["D"], p["W"]
        return math.pi * D * D / 4 if p["type"] == "disk" else D * W

    def perimeter(self, p):
        """Orifice perimeter [mm] (the outlet column's sides)."""
        D, W = p["D"], p["W"]
        return math.pi * D if p["type"] == "disk" else 2 * (D + W)

    def cross_section(self, p):
        """Area of a horizontal section of the silo's straight part
        [mm^2]."""
        raise NotImplementedError

    def volume(self, p):
        """Volume of the silo [mm^3], without the outlet column."""
        return self.cross_section(p) * p["H"]

    def centre(self, p):
        """Centre of the orifice [mm]."""
        if p["orifice"] == "bottom":
            return (0.0, 0.0, 0.0)
        return (p["L"] / 2, 0.0, p["zo"] + p["D"] / 2)

    def mesh_orifice_area(self, p):
        """Area [mm^2] of the mesh's orifice patch: of the 5-degree wedge
        (axi), of the slice (2D); with -outlet the outlet column's sides and
        end."""
        D, h = p["D"], p["outlet"]
        if p["dim"] == "axi":
            a = WEDGE
            return (D / 2) ** 2 * math.sin(a) * math.cos(a) \
                + 2 * D / 2 * math.sin(a) * h
        if p["dim"] == "2":
            return (D + 2 * h) * p["T"]
        return self.S0(p) + self.perimeter(p) * h

    def mesh_volume(self, p):
        """Volume [mm^3] of the mesh: the silo and its outlet column, as a
        5-degree wedge with straight chords (axi) or a slice (2D)."""
        v = self.volume(p) + self.S0(p) * p["outlet"]
        if p["dim"] == "axi":
            return v * math.sin(WEDGE) * math.cos(WEDGE) / math.pi
        return v

    # ----------------------------------------------------------- siloCase

    def preset(self, p):
        """The Table I row whose orifice (bottom/lateral, disk/slot)
        matches; the silo shape breaks the tie."""
        raise NotImplementedError

    def case_entries(self, p):
        """Shape-specific siloParameters entries [(key, value in m or as
        given, comment)]."""
        return []

    def summary(self, p):
        """The shape's part of siloMesh's one-line summary."""
        return "%s silo L=%g H=%g" % (self.name, p["L"], p["H"])

    # -------------------------------------------------------- mesh routes

    def orifice_patch(self, p, x, y, z):
        """blockMesh: the patch of a face on the orifice's side of the
        block at (x, y, z): orifice (orificeRim in a grain-free rim,
        siloMesh -rim) or walls."""
        return "orifice" if self.in_orifice(p, x, y, z) else "walls"

    def in_orifice(self, p, x, y, z):
        """Whether the point (a face centre on the orifice's wall, or a
        block centre of the outlet column) lies inside the orifice's
        cross-section (the coordinate normal to the orifice is ignored)."""
        raise NotImplementedError

    def block_axes(self, p):
        """(X, Y, Z, coord): gdf.mesh.grading.Axis breakpoints in the
        block coordinates and the map coord(x, y, z) to the mesh."""
        raise ParamError("-mesher blockMesh cannot mesh a %s silo in -dim %s"
                         % (self.name, p["dim"]))

    def hex_floor(self, p, s):
        """Append the gmsh lines of the floor mesh (surfaces fl()) to s;
        returns a context dict for z_stages and hex_orifice_boxes."""
        raise NotImplementedError

    def z_stages(self, p, ctx):
        """(z0, z1, sizes) stages of the vertical extrusion."""
        from ..grading import graded_sizes, uniform_sizes
        H, D, rf, dx, r = p["H"], p["D"], p["refine"], p["dx"], p["ratio"]
        if p["orifice"] == "bottom":
            return [(0.0, H, graded_sizes(H, rf, dx, r))]
        zo = p["zo"]
        st = []
        if zo > 0:
            st.append((0.0, zo, graded_sizes(zo, rf, dx, r)[::-1]))
        st.append((zo, zo + D, uniform_sizes(D, rf)))
        st.append((zo + D, H, graded_sizes(H - zo - D, rf, dx, r)))
        return st

    def hex_orifice_boxes(self, p, ctx, big):
        """Bounding boxes (x0, y0, z0, x1, y1, z1) holding the orifice's
        faces of the extruded mesh (before hex_map)."""
        e = 1e-3
        D, W = p["D"], p["W"]
        hx = D / 2 * (1.1 if p["type"] == "disk" else 1.0)
        hy = D / 2 * 1.1 if p["type"] == "disk" else W / 2
        return [(-hx - e, -hy - e, -e, hx + e, hy + e, e)]

    def hex_map(self, p):
        """None, or a function (x, y, z) -> (x, y, z) [mm] applied to the
        points of the extruded mesh."""
        return None

    def tet_solid(self, p, s):
        """Append the OpenCASCADE solid (volume 1) and its orifice surfaces
        tool() (imprinted with BooleanFragments unless the method says
        'no imprint' by returning False)."""
        raise NotImplementedError

    def tet_orifice_boxes(self, p, big):
        """Bounding boxes of the orifice faces of the tetrahedral mesh."""
        e = 1e-3
        D, W = p["D"], p["W"]
        hx = D / 2
        hy = (D if p["type"] == "disk" else W) / 2
        return [(-hx - e, -hy - e, -e, hx + e, hy + e, e)]

    def section(self, p):
        """The x-z section for the 2D-meshed routes (axi wedge, 2D slice):
        (loops, orifice) with loops a list of closed polygons [(x, z,
        patch of the edge to the next point)] sharing edges where they
        touch, and orifice the (x0, z0, x1, z1) segment of the orifice
        plane (where the cells are refine in size)."""
        raise ParamError("-mesher gmsh cannot mesh a %s silo in -dim %s"
                         % (self.name, p["dim"]))
