"""gdf.mesh.shapes.cylinder: the flat-bottomed cylinder of Table I (rows
1-3), diameter L, height H, with a bottom disk or slot centred in the floor
or a lateral disk or slot on the +x wall."""
import math

from ..grading import (Axis, graded_sizes, uniform_count, uniform_sizes)
from .. import gmsh
from .base import Shape, ParamError, WEDGE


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


def outer_arcs(p, phi, n0, R):
    """Transfinite arcs of the outer circle (known node counts: an even
    number of boundary edges lets Blossom recombine to all quads):
    (a0, a1, n, progression) in degrees, the first arc (-phi, phi) holding
    a lateral orifice of n0 cells, and the area-preserving radius Rp (the
    polygon through the boundary nodes encloses pi R^2, so the volume is
    exact)."""
    rf, dx, r = p["refine"], p["dx"], p["ratio"]
    arcs = []
    if p["orifice"] == "lateral":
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
        fill = [x for x in (90.0, 180.0, 270.0) if a + 5 < x < end - 5]
        for x in fill + [end]:
            arcs.append((a, x, uniform_count(math.radians(x - a) * R, dx),
                         1.0))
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
        ssin += sum(math.sin(math.radians(a1 - a0) * x / sum(w)) for x in w)
    return arcs, R * math.sqrt(2 * math.pi / ssin)


class Cylinder(Shape):
    name = "cylinder"
    title = "flat-bottomed cylinder, diameter L"
    L, H = 40.0, 540.0
    dims = ("3", "axi")
    blockmesh = ("axi",)

    def defaults(self, p):
        if p["type"] is None:
            p["type"] = "slot" if p["dim"] == "2" else "disk"
        Shape.defaults(self, p)

    def validate(self, p):
        L, D, W = p["L"], p["D"], p["W"]
        if p["orifice"] == "bottom":
            if p["type"] == "disk" and not D < L:
                raise ParamError("-D %g: bottom disk needs 0 < D < L = %g"
                                 % (D, L))
            if p["type"] == "slot" and not math.hypot(D, W) < L:
                raise ParamError(
                    "-D %g -W %g: bottom slot must fit in the floor, "
                    "sqrt(D^2+W^2) < L = %g" % (D, W, L))
        elif not W < L:
            raise ParamError("-%s %g: lateral orifice needs width < L = %g"
                             % ("D" if p["type"] == "disk" else "W", W, L))

    # ---------------------------------------------------------- analytics

    def cross_section(self, p):
        return math.pi * p["L"] ** 2 / 4

    def preset(self, p):
        lateral = p["orifice"] == "lateral"
        if p["type"] == "disk":
            return "cylinderLateralDisk" if lateral else "cylinderBottomDisk"
        return "cylinderLateralSlot" if lateral else "boxBottomSlot"

    # -------------------------------------------------------- mesh routes

    def in_orifice(self, p, x, y, z):
        # blockMesh meshes the cylinder as the axi wedge: x is the radius
        return x < p["D"] / 2

    def orifice_patch(self, p, x, y, z):
        if p["rim"] > 0 and p["D"] / 2 - p["rim"] < x < p["D"] / 2:
            return "orificeRim"
        return Shape.orifice_patch(self, p, x, y, z)

    def block_axes(self, p):
        """The 5-degree wedge: vertices at (x cos 2.5deg, -/+ x sin 2.5deg,
        z); the axis vertices collapse."""
        if p["dim"] != "axi":
            return Shape.block_axes(self, p)
        R, D, H = p["L"] / 2, p["D"], p["H"]
        rf, dx, r = p["refine"], p["dx"], p["ratio"]
        X, Y, Z = Axis(), Axis(), Axis()
        w = p["rim"]
        if w > 0:
            # the rim's inner edge is a mesh line on every mesh
            X.add(0, D / 2 - w, uniform_sizes(D / 2 - w, rf))
            X.add(D / 2 - w, D / 2, uniform_sizes(w, rf))
        else:
            X.add(0, D / 2, uniform_sizes(D / 2, rf))
        X.add(D / 2, R, graded_sizes(R - D / 2, rf, dx, r))
        Y.add(-1, 1, [2])
        if p["outlet"] > 0:
            Z.add(-p["outlet"], 0,
                  graded_sizes(p["outlet"], rf, dx, r)[::-1])
        Z.add(0, H, graded_sizes(H, rf, dx, r))
        a = WEDGE

        def coord(x, y, z):
            return (x * math.cos(a), y * x * math.sin(a), z)
        return X, Y, Z, coord

    def section(self, p):
        """The axi wedge's section: r in [0, L/2], z in [0, H], the orifice
        [0, D/2] on the floor (with -outlet, the column below it)."""
        if p["dim"] != "axi":
            return Shape.section(self, p)
        R, r0, H, h = p["L"] / 2, p["D"] / 2, p["H"], p["outlet"]
        silo = [(0, 0, None if h > 0 else "orifice"), (r0, 0, "walls"),
                (R, 0, "walls"), (R, H, "top"), (0, H, "axis")]
        loops = [silo]
        if h > 0:
            loops.append([(0, -h, "orifice"), (r0, -h, "orifice"),
                          (r0, 0, None), (0, 0, "axis")])
        return loops, (0, 0, r0, 0)

    def hex_floor(self, p, s):
        """Unstructured recombined disk: transfinite outer arcs (a lateral
        orifice's arc or staircase segments first), the bottom orifice (if
        any) as an inner curve."""
        L, W = p["L"], p["W"]
        rf = p["refine"]
        lat = p["orifice"] == "lateral"
        R = L / 2
        ctx = {}
        s.append("lc = %.9g;" % p["dx"])
        s.append("pc = newp; Point(pc) = {0, 0, 0};")
        stair = lat and p["type"] == "disk"
        if stair:
            nrow, hrow, rows, dseg = staircase(p)
            n0 = 2 * max(rows)
            Rp = R
            for it in range(4):
                dth = 2 * math.asin(dseg / (2 * Rp))
                phi = math.degrees(n0 / 2 * dth)
                arcs, Rp = outer_arcs(p, phi, n0, R)
            dth = 2 * math.asin(dseg / (2 * Rp))
            a0 = -phi
            arcs = [(a0 + j * math.degrees(dth),
                     a0 + (j + 1) * math.degrees(dth), 1, 1.0)
                    for j in range(n0)] + arcs[1:]
            ctx.update(rows=rows, hrow=hrow, dth=dth)
        elif lat:
            # W is the developed width along the wall: the n0 chords of
            # the orifice arc add up to W exactly (area D*W exact)
            n0 = uniform_count(W, rf)
            Rp = R
            for it in range(4):
                phi = math.degrees(n0 * math.asin(W / (2 * n0 * Rp)))
                arcs, Rp = outer_arcs(p, phi, n0, R)
        else:
            arcs, Rp = outer_arcs(p, 0.0, 0, R)
        ctx["Rp"] = Rp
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
        gmsh.floor_with_orifice(p, s, "oarc()")
        return ctx

    def z_stages(self, p, ctx):
        if not (p["orifice"] == "lateral" and p["type"] == "disk"):
            return Shape.z_stages(self, p, ctx)
        # the staircase: one extrusion stage per row of the lateral disk
        H, D, dx, r = p["H"], p["D"], p["dx"], p["ratio"]
        zo = p["zo"]
        st = []
        if zo > 0:
            st.append((0.0, zo, graded_sizes(zo, p["refine"], dx, r)[::-1]))
        n, h, rows, d = staircase(p)
        for k in range(n):
            st.append((zo + k * h, zo + (k + 1) * h, [h]))
        st.append((zo + D, H, graded_sizes(H - zo - D, h, dx, r)))
        return st

    def hex_orifice_boxes(self, p, ctx, big):
        if p["orifice"] == "bottom":
            return Shape.hex_orifice_boxes(self, p, ctx, big)
        e = 1e-3
        L, D, W, zo = p["L"], p["D"], p["W"], p["zo"]
        if p["type"] == "disk":
            rows, hrow, dth, Rp = (ctx["rows"], ctx["hrow"], ctx["dth"],
                                   ctx["Rp"])
            ob = []
            for k, ik in enumerate(rows):
                yb = Rp * math.sin((ik + 0.5) * dth)
                ob.append((Rp * math.cos((max(rows) + 0.5) * dth), -yb,
                           zo + k * hrow - e, big, yb,
                           zo + (k + 1) * hrow + e))
            return ob
        xmin = math.sqrt((L / 2) ** 2 - (W / 2) ** 2) - e
        m = 0.01 * W + e   # the area-preserving radius is ~0.2 % > R
        return [(xmin, -W / 2 - m, zo - e, big, W / 2 + m, zo + D + e)]

    def tet_solid(self, p, s):
        R, H, D, W, zo = p["L"] / 2, p["H"], p["D"], p["W"], p["zo"]
        s.append("Cylinder(1) = {0, 0, 0, 0, 0, %.12g, %.12g};" % (H, R))
        if p["orifice"] == "bottom":
            gmsh.tet_bottom_tool(p, s)
            return True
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
        return True

    def tet_orifice_boxes(self, p, big):
        if p["orifice"] == "bottom":
            return Shape.tet_orifice_boxes(self, p, big)
        R, D, W, zo = p["L"] / 2, p["D"], p["W"], p["zo"]
        xmin = math.sqrt(R * R - (W / 2) ** 2) - 0.01
        return [(xmin, -W / 2 - 0.01, zo - 0.01, big, W / 2 + 0.01,
                 zo + D + 0.01)]
