"""gdf.polymesh: a small reader of an ASCII constant/polyMesh (points,
faces, boundary) and polygon geometry, for the mesher's report and the
mesh tests."""
import math
import os
import re


def body(fn):
    """The text of an OpenFOAM file after its FoamFile header (ASCII only:
    RuntimeError for a binary file)."""
    with open(fn) as f:
        t = f.read()
    if re.search(r"format\s+binary", t[:2000]):
        raise RuntimeError("%s is binary" % fn)
    t = t[t.index("FoamFile"):]
    return t[t.index("}") + 1:]


def read_boundary(case):
    """[(name, type, nFaces, startFace)] of constant/polyMesh/boundary."""
    patches = []
    fn = os.path.join(case, "constant", "polyMesh", "boundary")
    for name, c in re.findall(r"(\w+)\s*\{([^}]*)\}", body(fn)):
        patches.append((name, re.search(r"type\s+(\w+);", c).group(1),
                        int(re.search(r"nFaces\s+(\d+)", c).group(1)),
                        int(re.search(r"startFace\s+(\d+)", c).group(1))))
    return patches


def read_mesh(case):
    """points [(x, y, z)], faces [[point labels]], patches (read_boundary)."""
    pm = os.path.join(case, "constant", "polyMesh")
    pts = [tuple(map(float, x.split()))
           for x in re.findall(r"\(([^()]*)\)",
                               body(os.path.join(pm, "points")))]
    faces = [list(map(int, x.split()))
             for x in re.findall(r"\d+\(([\d ]+)\)",
                                 body(os.path.join(pm, "faces")))]
    return pts, faces, read_boundary(case)


def face_geom(pts, f):
    """Vector area and vertex-average point of a polygon."""
    sx = sy = sz = 0.0
    for a, b in zip(f, f[1:] + f[:1]):
        p0, p1 = pts[a], pts[b]
        sx += p0[1] * p1[2] - p0[2] * p1[1]
        sy += p0[2] * p1[0] - p0[0] * p1[2]
        sz += p0[0] * p1[1] - p0[1] * p1[0]
    n = float(len(f))
    c = tuple(sum(pts[a][k] for a in f) / n for k in range(3))
    return (0.5 * sx, 0.5 * sy, 0.5 * sz), c


def patch_area(case, patch):
    """Summed face area of a patch [m^2]."""
    pts, faces, patches = read_mesh(case)
    for name, _, nf, sf in patches:
        if name == patch:
            return sum(math.sqrt(sum(x * x for x in face_geom(pts, f)[0]))
                       for f in faces[sf:sf + nf])
    raise KeyError("no patch %s in %s" % (patch, case))
