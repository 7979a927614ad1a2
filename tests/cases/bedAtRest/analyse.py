#!/usr/bin/python3
"""Checks of the bedAtRest case (coupled stage), at the end of the run
(T_WET, after T_WET - T_SETTLE s without fluid damping).

Expected state.  With F_int = F_D/eps - V_i rho_f g on the grains and its
reaction on the fluid, the continuous equations at rest (u = v = 0, so
F_D = 0) give for the fluid  0 = -grad p + eps rho_f g + (1 - eps) rho_f g,
i.e. grad p = rho_f g: the pore pressure is the pure-water hydrostatic one,
p = rho_f g (H - z), and the buoyant weight (rho_p - rho_f) V g of every
grain goes to the floor through the contacts.  (The "mixture" column
rho_mix g H, which also carries the buoyant weight of the grains, is the
pore pressure of a fluidised bed, not of one at rest; it is printed for
comparison.)

Checks (the SPH's own pressure of the lowest particle layer is 30-50 %
above the column even in pure water, from the wall force and the
truncated kernel, so the pore pressure is measured by a fit):
  - the bed stays at rest: 99 % of the grains within 0.05 d of where they
    started and every grain within 0.5 d (contact overlaps are ~1e-3 d; a
    single loose grain that rolls into a neighbouring hollow moves ~0.5 d,
    a bed that moves carries its grains along), mean grain speed below
    2 mm/s (below 1 % of the settling speed of one bead, 0.3 m/s);
  - the pore pressure is the water column: a least-squares fit
    p = p0 - k z over the fluid particles at least 2h from the side walls,
    the floor and the free surface gives k within 5 % of rho_f g and
    p0 within 5 % of rho_f g H (H the water level, top particles + dx/2);
    the mixture column would be 26 % above at the floor;
  - the fluid is at rest: mean fluid speed below 1.5 cm/s over all and
    below 3 cm/s in the bed (eps < 0.9), where a 3 cm/s slip drags a bead
    with ~12 % of its buoyant weight (Di Felice at eps 0.45), which cannot
    lift it;
  - the interaction force on the grains adds up to their buoyancy
    N V rho_f g within 1 % (no net drag on a bed at rest).  The grains on
    the floor and the side walls get their full buoyancy through the open
    fraction of their kernels (demSphCoupling openFractionAtWalls): with
    openFractionAtWalls false the bed gets -1.1 %, and with the old
    shepardRamp wetness as well -3.2 % (measured on this case).

    analyse.py CASE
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

GRAIN_DISP99 = 0.05     # 99 % quantile of the displacements / d
GRAIN_DISP = 0.5        # max displacement / d
GRAIN_SPEED = 2e-3      # mean grain speed, m/s
P_TOL = 0.05            # fitted pressure gradient and floor pressure
FLUID_SPEED = 1.5e-2    # mean fluid speed, m/s
FLUID_SPEED_BED = 3e-2  # mean fluid speed in the bed, m/s
F_TOL = 0.01            # interaction force against buoyancy


def main(case):
    times = [(t, n) for t, n in timeDirs(case)
             if os.path.isfile(os.path.join(case, n, "grains", "positions"))]
    t0, n0 = times[0]
    t1, n1 = times[-1]
    if t1 < sc.T_WET - 1e-9:
        print("FAIL run ended at %g < %g" % (t1, sc.T_WET))
        return 1
    x0 = readField(os.path.join(case, n0, "grains", "positions"))
    i0 = readField(os.path.join(case, n0, "grains", "id")).astype(int)
    x1 = readField(os.path.join(case, n1, "grains", "positions"))
    i1 = readField(os.path.join(case, n1, "grains", "id")).astype(int)
    U1 = readField(os.path.join(case, n1, "grains", "U"))
    d1 = readField(os.path.join(case, n1, "grains", "d"))
    start = dict(zip(i0, x0))
    disp = np.array([np.linalg.norm(x1[k] - start[i]) for k, i in
                     enumerate(i1)])
    speed = np.linalg.norm(U1, axis=1).mean()

    xf = readField(os.path.join(case, n1, "fluid", "positions"))
    pf = readField(os.path.join(case, n1, "fluid", "p"))
    uf = np.linalg.norm(readField(os.path.join(case, n1, "fluid", "U")),
                        axis=1)
    ef = readField(os.path.join(case, n1, "fluid", "eps"))
    level = xf[:, 2].max() + 0.5*sc.DX
    h = sc.H_SPH
    fit = ((xf[:, 0] > 2*h) & (xf[:, 0] < sc.L - 2*h)
           & (xf[:, 1] > 2*h) & (xf[:, 1] < sc.L - 2*h)
           & (xf[:, 2] > h) & (xf[:, 2] < level - h))
    A = np.vstack([np.ones(fit.sum()), xf[fit, 2]]).T
    (p0, slope), _, _, _ = np.linalg.lstsq(A, pf[fit], rcond=None)
    kRatio = -slope/(sc.RHO0*sc.G)
    pColumn = sc.RHO0*sc.G*level
    pRatio = p0/pColumn
    low = xf[:, 2] < 1.0*sc.DX
    pLowest = pf[low].mean()/(sc.RHO0*sc.G*(level - xf[low, 2].mean()))
    area = sc.L*sc.L
    Vg = math.pi/6*d1**3
    pMixture = pColumn + (sc.RHO_P - sc.RHO0)*sc.G*Vg.sum()/area
    inBed = ef < 0.9
    uMean = uf.mean()
    uBed = uf[inBed].mean() if inBed.any() else 0.0

    F = readField(os.path.join(case, n1, "coupling", "Fint"))
    Fz = F[:, 2].sum()
    B = sc.RHO0*sc.G*Vg.sum()

    print("t = %g s: grains displacement max %.3g d, 99 %% %.2g d, mean"
          " %.2g d; mean speed %.3g m/s" % (
              t1, disp.max()/sc.D, np.quantile(disp, 0.99)/sc.D,
              disp.mean()/sc.D, speed))
    print("fluid: level %.4f m, pressure fit (%d particles): gradient %.3f"
          " rho_f g, floor %.1f Pa = %.3f rho_f g H (mixture column %.3f);"
          " lowest layer %.2f of its column" % (
              level, fit.sum(), kRatio, p0, pRatio, pMixture/pColumn,
              pLowest))
    print("fluid speed: mean %.3g m/s, in the bed (%d particles, eps < 0.9)"
          " %.3g m/s, max %.3g m/s" % (uMean, inBed.sum(), uBed, uf.max()))
    print("interaction force on the bed %.4e N, buoyancy %.4e N (%+.1f %%)"
          % (Fz, B, 100*(Fz/B - 1)))

    ok = True
    if (np.quantile(disp, 0.99) > GRAIN_DISP99*sc.D
            or disp.max() > GRAIN_DISP*sc.D or speed > GRAIN_SPEED):
        print("FAIL the bed moved")
        ok = False
    if abs(kRatio - 1) > P_TOL or abs(pRatio - 1) > P_TOL:
        print("FAIL pore pressure off the water column by more than %g %%"
              % (100*P_TOL))
        ok = False
    if uMean > FLUID_SPEED or uBed > FLUID_SPEED_BED:
        print("FAIL the fluid is not at rest")
        ok = False
    if abs(Fz/B - 1) > F_TOL:
        print("FAIL interaction force off the buoyancy by more than %g %%"
              % (100*F_TOL))
        ok = False
    if ok:
        print("PASS bed at rest (max displacement %.2g d), pore pressure ="
              " water column (gradient %+.1f %%, floor %+.1f %%), fluid mean"
              " speed %.2g m/s (bed %.2g), force on the bed = buoyancy"
              " within %.1f %%"
              % (disp.max()/sc.D, 100*(kRatio - 1), 100*(pRatio - 1),
                 uMean, uBed, 100*abs(Fz/B - 1)))
        return 0
    return 1


if __name__ == "__main__":
    sys.exit(main(sys.argv[1]))
