#!/usr/bin/python3
"""Terminal velocity of a sphere from the force balance of the coupling,

    (rho_p - rho_f) V g = F_D(v_t, eps)/eps,

with the drag laws of src/demSphCoupling (Re = eps d |u - v|/nu), solved by
bisection.  Independent of the C++ code: the formulas are written out here.

    forceBalance.py d rhoP [eps] [law]   -> prints v_t (m/s, signed along g)
"""
import math
import sys

RHO_F = 1000.0
NU = 1e-6
G = 9.81


def drag_diFelice(d, eps, u):
    """|F_D| of Di Felice (1994) for slip speed u"""
    if u <= 0:
        return 0.0
    Re = eps*d*u/NU
    Cd = (0.63 + 4.8/math.sqrt(Re))**2
    chi = 3.7 - 0.65*math.exp(-0.5*(1.5 - math.log10(Re))**2)
    return 0.125*Cd*RHO_F*math.pi*d*d*u*u*eps**(2 - chi)


def drag_schillerNaumann(d, eps, u, n=3.65):
    if u <= 0:
        return 0.0
    Re = eps*d*u/NU
    Cd = 0.44 if Re > 1000 else 24/Re*(1 + 0.15*Re**0.687)
    return 0.125*Cd*RHO_F*math.pi*d*d*u*u*eps**(2 - n)


def drag_stokes(d, eps, u, n=3.7):
    return 3*math.pi*RHO_F*NU*d*eps**(1 - n)*u


LAWS = {
    "diFelice": drag_diFelice,
    "schillerNaumann": drag_schillerNaumann,
    "stokes": drag_stokes,
}


def terminal_velocity(d, rho_p, eps=1.0, law="diFelice"):
    """Signed terminal speed: > 0 sinking (along g), < 0 rising"""
    drag = LAWS[law]
    V = math.pi/6*d**3
    W = abs(rho_p - RHO_F)*V*G
    lo, hi = 0.0, 10.0
    for _ in range(200):
        mid = 0.5*(lo + hi)
        if drag(d, eps, mid)/eps > W:
            hi = mid
        else:
            lo = mid
    v = 0.5*(lo + hi)
    return v if rho_p > RHO_F else -v


if __name__ == "__main__":
    d = float(sys.argv[1])
    rho_p = float(sys.argv[2])
    eps = float(sys.argv[3]) if len(sys.argv) > 3 else 1.0
    law = sys.argv[4] if len(sys.argv) > 4 else "diFelice"
    print("%.6g" % terminal_velocity(d, rho_p, eps, law))
