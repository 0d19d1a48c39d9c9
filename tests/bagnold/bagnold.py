#!/usr/bin/python3
"""Bagnold profile for tests/bagnold, parametrised by the slope angle, the
one place it is set (default 25 degrees, or the environment variable
BAGNOLD_THETA [deg]):
  'setup caseDir'        writes constant/g (slope-normal g cos(theta)) and
                         the along-slope body force rho g sin(theta) of
                         constant/fvOptions for the angle;
  'init f 0/U'           writes f times the profile as the initial velocity;
  'steady caseDir tol'   exit 0 when the last two time directories differ by
                         less than tol (max |du|, relative to the surface
                         velocity), printing the change;
  'check caseA caseB'    compares the latest time of both runs with Bagnold.
Imported by tests/wallFriction for the layer's constants and profile."""
import math, os, sys
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "lib"))
import numpy as np

muS, dmu, I0, d, phib, rhoP, g = 0.4, 0.28, 0.4, 0.5e-3, 0.6, 2500.0, 9.81
h = 0.01; n = 40
thetaDeg = float(os.environ.get("BAGNOLD_THETA", "25"))
theta = math.radians(thetaDeg)
gc = g*math.cos(theta)              # slope-normal gravity
gs = g*math.sin(theta)              # along-slope gravity
t = math.tan(theta)
if not muS < t < muS + dmu:
    sys.exit(f"bagnold.py: theta {thetaDeg} deg has no steady mu(I) flow:"
             f" tan(theta) must lie in (muS, muS + dmu) = ({muS}, {muS + dmu})")
Ia = I0*(t - muS)/(muS + dmu - t)


def bagnold(z):
    return (2/3)*(Ia/d)*math.sqrt(phib*gc)*(h**1.5 - (h - z)**1.5)


def times(case):
    ts = []
    for name in os.listdir(case):
        try:
            ts.append((float(name), name))
        except ValueError:
            pass
    return [name for _, name in sorted(ts)]


def change(case):
    """max |du| between the last two time directories of case, relative to
    the surface velocity (None with fewer than three)"""
    from foamfields import read_internal
    ts = times(case)
    if len(ts) < 3:
        return None
    u0 = read_internal(os.path.join(case, ts[-2], "U"))[:, 0]
    u1 = read_internal(os.path.join(case, ts[-1], "U"))[:, 0]
    return np.max(np.abs(u1 - u0))/np.max(np.abs(u1))


def setup(case):
    """constant/g and constant/fvOptions for theta"""
    p = os.path.join(case, "constant", "g")
    s = open(p).read()
    s = s.replace("value (0 0 -GCOS);", "value (0 0 -%.10g);" % gc)
    assert "%.10g" % gc in s, "constant/g: value line not found"
    open(p, "w").write(s)
    p = os.path.join(case, "constant", "fvOptions")
    s = open(p).read()
    s = s.replace("U           ((RHOGSIN 0 0) 0);",
                  "U           ((%.10g 0 0) 0);" % (phib*rhoP*gs))
    assert "%.10g" % (phib*rhoP*gs) in s, "fvOptions: source line not found"
    open(p, "w").write(s)


def main():
    if sys.argv[1] == "setup":
        setup(sys.argv[2])
        sys.exit(0)
    if sys.argv[1] == "steady":
        case, tol = sys.argv[2], float(sys.argv[3])
        ch = change(case)
        if ch is None:
            sys.exit(1)
        ts = times(case)
        print(f"{case}: t {ts[-2]} -> {ts[-1]} s, max change {100*ch:.4f} % of u_surface")
        sys.exit(0 if ch < tol else 1)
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
        last = times(case)[-1]
        z = read_internal(os.path.join(case, last, "C"))[:, 2]
        us.append(read_internal(os.path.join(case, last, "U"))[:, 0])
    ua = bagnold(z)
    ok = True
    for name, u in zip(("from 0.9x", "from 1.1x"), us):
        err = np.max(np.abs(u - ua))/ua.max()
        print(f"{name}: surface u {u.max():.5f} m/s (Bagnold {ua.max():.5f}), "
              f"max error {100*err:.3f} %")
        print(("PASS" if err <= 0.02 else "FAIL")
              + f" bagnold {thetaDeg:g} deg {name}: profile within 2 % of Bagnold ({100*err:.3f} %)")
        ok = ok and err <= 0.02
    gap = np.max(np.abs(us[0] - us[1]))/ua.max()
    print(("PASS" if gap <= 0.01 else "FAIL")
          + f" bagnold {thetaDeg:g} deg: runs from both sides agree within 1 % ({100*gap:.3f} %)")
    sys.exit(0 if ok and gap <= 0.01 else 1)


if __name__ == "__main__":
    main()
