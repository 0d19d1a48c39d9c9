#!/usr/bin/python3
"""Bagnold profile for tests/bagnold: 'init f 0/U' writes f times the
profile as the initial velocity; 'check caseA caseB' compares.  Imported
by tests/wallFriction for the layer's constants and profile."""
import math, os, sys
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "lib"))
import numpy as np

muS, dmu, I0, d, phib = 0.4, 0.28, 0.4, 0.5e-3, 0.6
theta = math.radians(25.0); gc = 8.890882; h = 0.01; n = 40
t = math.tan(theta)
Ia = I0*(t - muS)/(muS + dmu - t)


def bagnold(z):
    return (2/3)*(Ia/d)*math.sqrt(phib*gc)*(h**1.5 - (h - z)**1.5)


def main():
    if sys.argv[1] == "init":
        f, path = float(sys.argv[2]), sys.argv[3]
        z = (np.arange(n) + 0.5)*h/n
        s = open(path).read().replace(
            "internalField uniform (0 0 0);",
            "internalField nonuniform List<vector> %d (%s);"
            % (n, " ".join("(%.10g 0 0)" % (f*bagnold(zz)) for zz in z)))
        open(path, "w").write(s)
        sys.exit(0)

    from foamfields import read_internal
    us = []
    for case in sys.argv[2:4]:
        z = read_internal(os.path.join(case, "3", "C"))[:, 2]
        us.append(read_internal(os.path.join(case, "3", "U"))[:, 0])
    ua = bagnold(z)
    ok = True
    for name, u in zip(("from 0.9x", "from 1.1x"), us):
        err = np.max(np.abs(u - ua))/ua.max()
        print(f"{name}: surface u {u.max():.5f} m/s (Bagnold {ua.max():.5f}), "
              f"max error {100*err:.3f} %")
        print(("PASS" if err <= 0.02 else "FAIL")
              + f" bagnold {name}: profile within 2 % of Bagnold ({100*err:.3f} %)")
        ok = ok and err <= 0.02
    gap = np.max(np.abs(us[0] - us[1]))/ua.max()
    print(("PASS" if gap <= 0.01 else "FAIL")
          + f" bagnold: runs from both sides agree within 1 % ({100*gap:.3f} %)")
    sys.exit(0 if ok and gap <= 0.01 else 1)


if __name__ == "__main__":
    main()
