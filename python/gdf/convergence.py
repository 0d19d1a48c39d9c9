"""gdf.convergence: discretisation error from three meshes (bin/siloMeshStudy,
validation/dilatancy/post.py).

Richardson extrapolation with the observed order and Roache's grid
convergence index, as in the procedure of Celik, Ghia, Roache, Freitas,
Coleman and Raad (2008), "Procedure for estimation and reporting of
uncertainty due to discretization in CFD applications", J. Fluids Eng.
130, 078001: with cell sizes h1 < h2 < h3 (fine to coarse), solutions
f1, f2, f3 and f = f0 + c h^p,

    e21 = f2 - f1, e32 = f3 - f2,  e32/e21 = r21^p (r32^p - 1)/(r21^p - 1)
    f_ext = (r21^p f1 - f2)/(r21^p - 1),  GCI_fine = 1.25 |e21/f1|/(r21^p - 1)

with r21 = h2/h1, r32 = h3/h2.  p is the root of the first line in
[0.5, 4] (bisection; for r21 = r32 it is ln(e32/e21)/ln r).  Where the
steps change sign (oscillatory) or do not shrink fast enough for an order
of at least 0.5, there is no extrapolation, and the result says why.
"""
import math


def richardson(h, f, safety=1.25, pmin=0.5, pmax=4.0):
    """Observed order, extrapolated value and fine-mesh GCI of three
    solutions f on cells of size h (any order; both of length 3).

    Returns a dict: p, fExt, gciFine (relative to the finest value; nan
    without an order), monotone (bool), note ('' or why there is no
    extrapolation)."""
    if len(h) != 3 or len(f) != 3:
        raise ValueError("richardson: three cell sizes and three values")
    (h1, f1), (h2, f2), (h3, f3) = sorted(zip(map(float, h), map(float, f)))
    if not 0 < h1 < h2 < h3:
        raise ValueError("richardson: cell sizes must be positive and distinct")
    r21, r32 = h2/h1, h3/h2
    e21, e32 = f2 - f1, f3 - f2
    out = dict(p=float("nan"), fExt=float("nan"), gciFine=float("nan"),
               monotone=e21*e32 > 0, note="")
    if e21 == 0 or e32 == 0:
        out["note"] = "two meshes give the same value: no order"
        return out
    if e21*e32 < 0:
        out["note"] = "oscillatory: the values go up and down with the mesh"
        return out
    ratio = e32/e21

    def g(p):
        return r21**p*(r32**p - 1)/(r21**p - 1) - ratio

    lo, hi = pmin, pmax
    if g(lo)*g(hi) > 0:
        out["note"] = ("the steps do not shrink as an order in [%g, %g] "
                       "would: not in the asymptotic range" % (pmin, pmax))
        return out
    for _ in range(200):
        mid = 0.5*(lo + hi)
        if g(lo)*g(mid) > 0:
            lo = mid
        else:
            hi = mid
    p = 0.5*(lo + hi)
    out["p"] = p
    out["fExt"] = (r21**p*f1 - f2)/(r21**p - 1)
    if f1:
        out["gciFine"] = safety*abs(e21/f1)/(r21**p - 1)
    return out
