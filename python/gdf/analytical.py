"""gdf.analytical: the analytical model of Zhou et al. (2019), Eqs. (1),
(2), (8), (17)-(25), written straight from the paper, in Python (the C++
one is libsiloFlowModel).  validation/analytical/reference_model.py, which
generated the reference values of tests/unit/Test-siloFlowModel, is this
module; siloFit fits its parameters.

Eq. (23) is used literally where 1 - s*Ni > 0; elsewhere the quadratic (21)
is solved with numpy.roots and the positive root taken."""
import math
import numpy as np

# Fitted parameters of Table I (C = C0 or C0l, aD = alpha_D, aW = alpha_W,
# g2 = gamma_2, lam = lambda, xi = xi_phi) and the geometry of Figs. 2, 7, 9
PRESETS = {
    "cylinderBottomDisk":  dict(lat=False, disk=True,  D=0.01, W=None,   C=0.69, beta=0.08, aD=0.81, aW=0,    g2=0,    lam=1,    xi=0.83),
    "cylinderLateralDisk": dict(lat=True,  disk=True,  D=0.02, W=None,   C=0.36, beta=0.08, aD=0.82, aW=0,    g2=0,    lam=0.27, xi=1.0),
    "cylinderLateralSlot": dict(lat=True,  disk=False, D=0.02, W=0.01,   C=0.49, beta=0.07, aD=0.45, aW=0.59, g2=1.13, lam=0.27, xi=0.96),
    "boxBottomSlot":       dict(lat=False, disk=False, D=0.01, W=0.0035, C=0.86, beta=0.08, aD=0.81, aW=0,    g2=0,    lam=1,    xi=1.0),
    "boxLateralSlot":      dict(lat=True,  disk=False, D=0.01, W=0.0035, C=0.41, beta=0.19, aD=0.0,  aW=0.64, g2=0.56, lam=0.23, xi=1.0),
}


def model(name, Qair, d=538e-6, phib=0.6, A=1.0, darcy=False, D=None, W=None,
          rhop=2500.0, rhof=1.2, etaf=1.8e-5, g=9.81, params=None):
    """Eq. (23) for the Table I preset name, with the fitted parameters of
    the preset overridden by params (keys of PRESETS: C, beta, aD, aW, g2,
    lam, xi).  Returns Q, Q0 [kg/s], Qt, Nv, Ni."""
    p = dict(PRESETS[name])
    p.update(params or {})
    D = D if D is not None else p["D"]
    W = W if W is not None else p["W"]
    GD = 1 - p["aD"]*math.exp(-p["beta"]*D/d)
    if p["lat"] and not p["disk"]:
        GW = 1 - p["aW"]*math.exp(-p["beta"]*W/d)
        F = (1 + p["g2"]*D/W)**-0.5
        S0 = D*W
        Q0 = p["C"]*rhop*phib*GD*GW*F*W*math.sqrt(g*D**3)      # Eq. (24)
        phio = p["xi"]*phib*GD*GW                              # Eq. (25)
    else:
        S0 = math.pi*D**2/4 if p["disk"] else D*W
        Q0 = p["C"]*phib*rhop*GD*S0*math.sqrt(g*D)             # Eq. (1)
        phio = p["xi"]*phib*GD                                 # Eq. (2)
    kv = (1 - phio)**3*d**2/(150*phio**2)                      # Eq. (8)
    ki = (1 - phio)**3*d**2/(1.75*phio)
    gl = p["lam"]*g
    Nv = etaf*Q0/(phio**2*rhop**2*kv*gl*S0)                    # Eq. (22)
    Ni = 0.0 if darcy else rhof*d*Q0**2/(phio**3*rhop**3*ki*gl*S0**2)
    Qt = phio*rhop*Qair/Q0
    if Qt == 1:
        return dict(Q=Q0, Q0=Q0, Qt=Qt, Nv=Nv, Ni=Ni)
    s = 1.0 if Qt > 1 else -1.0
    ANv = A*Nv
    if 1 - s*Ni > 0:                                           # Eq. (23)
        Delta = ANv**2 + 4*(1 + ANv*Qt) + s*4*Ni*(Qt**2 - 1)
        Qb = (-s*2*Ni*Qt - ANv + math.sqrt(Delta))/(2*(1 - s*Ni))
    else:                                                      # Eq. (21)
        r = np.roots([1 - s*Ni, ANv + 2*s*Ni*Qt, -(1 + ANv*Qt + s*Ni*Qt**2)])
        r = [x.real for x in r if abs(x.imag) < 1e-12 and x.real > 0]
        Qb = min(r, key=lambda x: abs(x - 0.5*(1 + Qt)))
    return dict(Q=Qb*Q0, Q0=Q0, Qt=Qt, Nv=Nv, Ni=Ni)
