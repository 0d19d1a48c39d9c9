"""gdf.fields: minimal readers of ASCII OpenFOAM fields (internalField
only), for tests, validation scripts and pictures (python3-numpy)."""
import re
import numpy as np


def read_internal(path):
    """internalField of an ASCII vol field: scalar -> (n,), vector -> (n,3)."""
    s = open(path).read()
    i = s.index("internalField")
    m = re.match(r"internalField\s+uniform\s+([^;]+);", s[i:])
    if m:
        v = m.group(1).strip()
        if v.startswith("("):
            return np.array([float(x) for x in v.strip("()").split()])
        return np.array(float(v))
    m = re.search(r"nonuniform\s+List<(\w+)>\s*(\d+)\s*\(", s[i:])
    kind, n = m.group(1), int(m.group(2))
    body = s[i + m.end():]
    if kind == "scalar":
        return np.array(body[:body.index(")")].split(), dtype=float)[:n]
    vals = re.findall(r"\(([^()]*)\)", body[:body.index(")\n;") + 1]
                      if ")\n;" in body else body)
    return np.array([[float(x) for x in t.split()] for t in vals[:n]])
