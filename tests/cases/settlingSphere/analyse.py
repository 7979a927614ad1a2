#!/usr/bin/python3
"""Terminal velocities of the settlingSphere case against the force balance.

For each sphere: the grain's vertical velocity v, a least-squares slope of
its height over the write times of the window in which the model's own
equation of motion (m dv/dt = (m - rho_f V) g - F_D(v)/eps, still fluid) has
reached 99 % of v_t, and which stays 3 cm clear of the bottom and of the
free surface; the slip v - u_f with u_f the fluid velocity interpolated to
the grain (<time>/coupling/Uf, mean over the window); the fluid fraction
seen by the grain (mean of <time>/coupling/eps); v_t from the force balance
at that eps and at eps = 1.

    analyse.py CASE [law]   -> table; exit 0 when both v and the slip are
                               within 5 % of v_t(eps) for every sphere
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
import forceBalance as fb  # noqa: E402
import setupCase as sc  # noqa: E402

TOL = 0.05


def t99(d, rho_p, eps, law):
    """Time for the model's ODE to reach 99 % of v_t from rest"""
    vt = abs(fb.terminal_velocity(d, rho_p, eps, law))
    V = math.pi/6*d**3
    m = rho_p*V
    W = abs(rho_p - fb.RHO_F)*V*fb.G
    drag = fb.LAWS[law]
    v, t, dt = 0.0, 0.0, 1e-5
    while v < 0.99*vt:
        v += dt*(W - drag(d, eps, v)/eps)/m
        t += dt
    return t


def main(case, law="diFelice"):
    times = [(t, n) for t, n in timeDirs(case)
             if os.path.isfile(os.path.join(case, n, "grains", "positions"))]
    if not times:
        print("FAIL no grains written in " + case)
        return 1

    # Track grains by id
    track = {}
    for t, n in times:
        ids = readField(os.path.join(case, n, "grains", "id")).astype(int)
        x = readField(os.path.join(case, n, "grains", "positions"))
        cfile = os.path.join(case, n, "coupling", "eps")
        eps = {}
        uf = {}
        if os.path.isfile(cfile):
            cid = readField(os.path.join(case, n, "coupling", "id"))
            ce = readField(cfile)
            cu = readField(os.path.join(case, n, "coupling", "Uf"))
            eps = dict(zip(cid.astype(int), ce))
            uf = dict(zip(cid.astype(int), cu.reshape(-1, 3)[:, 2]))
        for k, i in enumerate(ids):
            track.setdefault(i, []).append(
                (t, x[k], eps.get(i, np.nan), uf.get(i, np.nan)))

    ztop = sc.L[2]
    ok = True
    rows = []
    for k, (name, sp, d, z0) in enumerate(sc.SPHERES):
        xk = sc.x_of(k)
        gid = [i for i, tr in track.items() if abs(tr[0][1][0] - xk) < 0.01]
        if len(gid) != 1:
            print("FAIL sphere %s not found (%d candidates)" % (name, len(gid)))
            return 1
        tr = track[gid[0]]
        rho_p = sc.RHO[sp]
        t = np.array([r[0] for r in tr])
        z = np.array([r[1][2] for r in tr])
        e = np.array([r[2] for r in tr])
        u = np.array([r[3] for r in tr])

        # Window: the model's approach to v_t, then clear of bottom/surface
        eps_guess = np.nanmean(e) if np.isfinite(e).any() else 1.0
        t0 = sc.T_RELEASE + t99(d, rho_p, eps_guess, law)
        sel = (t >= t0) & (z > 0.03) & (z < ztop - 0.03)
        if sel.sum() < 4:
            print("FAIL sphere %s: %d samples in the window" % (name, sel.sum()))
            return 1
        v = np.polyfit(t[sel], z[sel], 1)[0]
        epsW = float(np.nanmean(e[sel]))
        slip = v - float(np.nanmean(u[sel]))
        vt = -fb.terminal_velocity(d, rho_p, epsW, law)    # along z
        vt1 = -fb.terminal_velocity(d, rho_p, 1.0, law)
        err = (v - vt)/abs(vt)
        errS = (slip - vt)/abs(vt)
        ok = ok and abs(err) < TOL and abs(errS) < TOL
        rows.append((name, d*1e3, rho_p, t[sel][0], t[sel][-1], sel.sum(),
                     epsW, v, slip, vt, vt1, 100*err, 100*errS))

    print("%-8s %5s %6s %11s %3s %7s %9s %9s %9s %9s %7s %7s" % (
        "sphere", "d/mm", "rho", "window/s", "n", "eps", "v/(m/s)", "slip",
        "v_t(eps)", "v_t(1)", "err/%", "slip/%"))
    for r in rows:
        print("%-8s %5.2f %6.0f %5.2f-%5.2f %3d %7.4f %9.5f %9.5f %9.5f %9.5f"
              " %+7.2f %+7.2f" % r)
    worst = max(max(abs(r[-1]), abs(r[-2])) for r in rows)
    if ok:
        print("PASS terminal velocities within %.1f %% of the %s force balance"
              " (%d spheres, worst %.2f %%)" % (100*TOL, law, len(rows), worst))
        return 0
    print("FAIL terminal velocity off the %s force balance by up to %.2f %%"
          % (law, worst))
    return 1


if __name__ == "__main__":
    sys.exit(main(*sys.argv[1:3]))
