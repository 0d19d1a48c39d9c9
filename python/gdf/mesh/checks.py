"""gdf.mesh.checks: siloMesh's report after meshing: checkMesh's figures
(cells, hexahedra, non-orthogonality, skewness, aspect ratio, volume, OK or
failed checks) and the orifice patch's area, summed from the ASCII
polyMesh, against the shape's analytic value."""
import re

from .. import polymesh
from ..tools import run


def check_report(text):
    """checkMesh's log -> dict of its figures."""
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


def orifice_area(case, p):
    """Orifice patch area [m^2] from an ASCII polyMesh (None if binary),
    with its grain-free rim (siloMesh -rim) if any."""
    try:
        a = polymesh.patch_area(case, "orifice")
        if p.get("rim", 0) > 0:
            a += polymesh.patch_area(case, "orificeRim")
        return a
    except Exception:
        return None


def check(case, shape, p):
    """Run checkMesh in case and print the report; returns (ok, figures)."""
    rc, log = run(["checkMesh"], case, "log.siloMesh.checkMesh", header=True)
    g = check_report(log)
    a = orifice_area(case, p)
    aa = shape.mesh_orifice_area(p)
    hexpc = 100.0 * g["hex"] / g["cells"] if g["cells"] else 0.0
    print("  cells            %s (%.1f %% hexahedra)" % (g["cells"], hexpc))
    print("  max non-ortho    %.2f deg" % g["nonOrth"])
    print("  max skewness     %.3f" % g["skew"])
    print("  max aspect ratio %.1f" % g["aspect"])
    print("  total volume     %.6g m^3" % g["volume"])
    if a is not None:
        print("  orifice area     %.6g mm^2 (analytic %.6g, %+.3f %%)%s"
              % (a * 1e6, aa, 100.0 * (a * 1e6 - aa) / aa,
                 " (outlet column)" if p["outlet"] > 0 else
                 " (with its grain-free rim %g mm)" % p["rim"]
                 if p.get("rim", 0) > 0 else ""))
    return rc == 0 and g["ok"], g
