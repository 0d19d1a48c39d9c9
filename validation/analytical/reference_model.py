#!/usr/bin/python3
"""Independent (of the C++ libsiloFlowModel) implementation of Zhou et al.
(2019), Eqs. (1), (2), (8), (17)-(25), written straight from the paper; it
generated the reference values of tests/unit/Test-siloFlowModel and
cross-checks siloFlowRate.  The code is gdf.analytical
(python/gdf/analytical.py); this file keeps its name and its printout."""
import os
import sys
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)),
                                "..", "..", "python"))
from gdf.analytical import PRESETS, model  # noqa: E402,F401


if __name__ == "__main__":
    for name in PRESETS:
        for Qair in (0.0, 2e-4):
            r = model(name, Qair)
            print(f"{name:22s} Qair={Qair:g}: Q={r['Q']:.12g} Q0={r['Q0']:.12g} "
                  f"Qt={r['Qt']:.6g} Nv={r['Nv']:.6g} Ni={r['Ni']:.6g}")
    for args in [("cylinderBottomDisk", 5e-4, 124e-6), ("cylinderBottomDisk", 1e-5, 124e-6)]:
        r = model(*args[:2], d=args[2])
        print(args, r)
