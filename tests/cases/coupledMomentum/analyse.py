#!/usr/bin/python3
"""Momentum balance of the coupledMomentum case.

At every write time t after the first one t0 (the grains are injected in
the first step): P(t) = sum m_a u_a + sum m_i v_i (fluid + grains),
error = |P(t) - P(t0) - (M_f + M_g) g (t - t0)|, against the impulse J that
the fluid gave the grains, J = sum m_i (v_i(t) - v_i(t0) - g (t - t0)) (the
grains do not touch each other: no contact forces).

The fluid integrates with kick-drift-kick leapfrog: the interaction force
of a step acts in its second half kick and again (as the last rate) in the
first half kick of the next step, while the DEM applies it over the whole
step.  At a write time the fluid has therefore received dt/2 F less of the
current exchange than the grains: P(t) - dt/2 sum_i F_i(t) is conserved
(up to the changes of dt), and that is what is checked (the plain error is
printed too).  F_i(t) from <t>/coupling/Fint, dt from <t>/uniform/time.

Also the fluid's density: in free fall, without walls, the only pressure is
the dynamic one of the flow the grains induce, at most rho_f v^2 with v the
initial slip 0.2 m/s: 40 Pa, rho/(eps rho0) - 1 = p/(rho0 c^2) = 4e-4 at
c = 10 m/s.  The grains appearing (first step) and moving through the fluid
must not compress it beyond that (couplingProperties holdFluidDensity; with
it off the density scatters by 0.9 %): |rho/(eps rho0) - 1| < 1e-3.

    analyse.py CASE   -> exit 0 when error < 0.1 % |J| at every time, J is
                         substantial (> 20 % of the grains' initial
                         momentum) and the density stays within 1e-3
"""
import math
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.environ.get("DEMPSPH_PROJECT_DIR") or
                                os.path.join(os.path.dirname(
                                    os.path.abspath(__file__)), "../../.."),
                                "python"))
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from dempsph.fields import readField, timeDirs  # noqa: E402
import setupCase as sc  # noqa: E402

G = np.array([0, 0, -9.81])


def state(case, name):
    d = os.path.join(case, name)
    mf = readField(os.path.join(d, "fluid", "mass"))
    Uf = readField(os.path.join(d, "fluid", "U"))
    dg = readField(os.path.join(d, "grains", "d"))
    rg = readField(os.path.join(d, "grains", "rho"))
    Ug = readField(os.path.join(d, "grains", "U")).reshape(-1, 3)
    ig = readField(os.path.join(d, "grains", "id")).astype(int)
    mg = rg*math.pi/6*dg**3
    # Lag of the fluid's half kicks (see above)
    F = readField(os.path.join(d, "coupling", "Fint")).reshape(-1, 3)
    dt = None
    with open(os.path.join(d, "uniform", "time")) as f:
        for line in f:
            if line.split()[:1] == ["deltaT"]:
                dt = float(line.split()[1].rstrip(";"))
    lag = 0.5*dt*F.sum(axis=0)
    rhoRatio = (readField(os.path.join(d, "fluid", "rho"))
                /(readField(os.path.join(d, "fluid", "eps"))*sc.RHO0))
    return mf, Uf, mg, Ug, ig, lag, rhoRatio


def main(case):
    times = [(t, n) for t, n in timeDirs(case)
             if os.path.isfile(os.path.join(case, n, "fluid", "U"))
             and os.path.isfile(os.path.join(case, n, "grains", "U"))]
    if len(times) < 3:
        print("FAIL only %d write times with both clouds" % len(times))
        return 1

    # Reference: the first write time (the grains are injected in the
    # first step)
    t0, n0 = times[0]
    mf0, Uf0, mg0, Ug0, ig0, lag0, rr0 = state(case, n0)
    nG = len(mg0)
    if nG != sc.N_GRAINS:
        print("FAIL %d grains injected, expected %d" % (nG, sc.N_GRAINS))
        return 1
    M = mf0.sum() + mg0.sum()
    P0 = (mf0[:, None]*Uf0).sum(axis=0) + (mg0[:, None]*Ug0).sum(axis=0)
    Pg0 = (mg0[:, None]*Ug0).sum(axis=0)
    Ug0ById = dict(zip(ig0, Ug0))

    ok = True
    worst = 0.0
    worstRho = np.abs(rr0 - 1).max()
    print("%8s %12s %12s %12s %12s" % ("t", "|J|", "|err|", "|err|/|J|",
                                       "plain/|J|"))
    for t, n in times[1:]:
        mf, Uf, mg, Ug, ig, lag, rr = state(case, n)
        worstRho = max(worstRho, np.abs(rr - 1).max())
        P = (mf[:, None]*Uf).sum(axis=0) + (mg[:, None]*Ug).sum(axis=0)
        plain = np.linalg.norm(P - P0 - M*G*(t - t0))
        err = np.linalg.norm(P - lag - (P0 - lag0) - M*G*(t - t0))
        U0 = np.array([Ug0ById[i] for i in ig])
        J = (mg[:, None]*(Ug - U0 - G*(t - t0))).sum(axis=0)
        r = err/np.linalg.norm(J)
        worst = max(worst, r)
        print("%8.4f %12.4e %12.4e %12.4e %12.4e" % (
            t, np.linalg.norm(J), err, r, plain/np.linalg.norm(J)))
        ok = ok and r < 1e-3
    Jend = np.linalg.norm(J)
    if Jend < 0.2*np.linalg.norm(Pg0):
        print("FAIL exchanged impulse %.3e too small against the grains'"
              " momentum %.3e: the test would not test" % (Jend,
                                                           np.linalg.norm(Pg0)))
        return 1
    print("fluid density: max |rho/(eps rho0) - 1| = %.2e (limit 1e-3)"
          % worstRho)
    if worstRho >= 1e-3:
        print("FAIL the grains compress the fluid: |rho/(eps rho0) - 1| up"
              " to %.2e" % worstRho)
        return 1
    if ok:
        print("PASS fluid + grains momentum changes only by gravity: error"
              " <= %.2e of the exchanged impulse (%d grains, %d fluid);"
              " fluid density within %.1e" % (worst, nG, len(mf0), worstRho))
        return 0
    print("FAIL momentum error up to %.3e of the exchanged impulse" % worst)
    return 1


if __name__ == "__main__":
    sys.exit(main(sys.argv[1]))
