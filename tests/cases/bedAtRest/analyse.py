#!/usr/bin/python3
"""Checks of the bedAtRest case (coupled stage).

  - the bed stays at rest: every grain within 0.1 d of where it started,
    mean grain speed below 2 mm/s at the end;
  - the fluid pressure at the bottom matches the column: the mean pressure
    of the lowest layer of fluid particles against rho_f g (H - z), H the
    water level (top particles + dx/2), within 10 %: the pore pressure of a
    bed at rest is hydrostatic, the buoyant weight of the bed goes to the
    floor through the contacts;
  - the interaction force on the grains adds up to their buoyancy
    N V rho_f g (within 10 %: no net drag on a bed at rest).

    analyse.py CASE
"""
import math
import os
import sys

import numpy as np

here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(here, "..", "couplingTools"))
sys.path.insert(0, here)
from caseTools import read_field, time_dirs  # noqa: E402
import setupCase as sc  # noqa: E402


def main(case):
    times = [(t, n) for t, n in time_dirs(case)
             if os.path.isfile(os.path.join(case, n, "grains", "positions"))]
    t0, n0 = times[0]
    t1, n1 = times[-1]
    if t1 < sc.T_WET - 1e-9:
        print("FAIL run ended at %g < %g" % (t1, sc.T_WET))
        return 1
    x0 = read_field(os.path.join(case, n0, "grains", "positions"))
    i0 = read_field(os.path.join(case, n0, "grains", "id")).astype(int)
    x1 = read_field(os.path.join(case, n1, "grains", "positions"))
    i1 = read_field(os.path.join(case, n1, "grains", "id")).astype(int)
    U1 = read_field(os.path.join(case, n1, "grains", "U"))
    d1 = read_field(os.path.join(case, n1, "grains", "d"))
    start = dict(zip(i0, x0))
    disp = np.array([np.linalg.norm(x1[k] - start[i]) for k, i in
                     enumerate(i1)])
    speed = np.linalg.norm(U1, axis=1).mean()

    xf = read_field(os.path.join(case, n1, "fluid", "positions"))
    pf = read_field(os.path.join(case, n1, "fluid", "p"))
    level = xf[:, 2].max() + 0.5*sc.DX
    low = xf[:, 2] < 1.0*sc.DX
    pBottom = pf[low].mean()
    pColumn = sc.RHO0*sc.G*(level - xf[low, 2].mean())

    F = read_field(os.path.join(case, n1, "coupling", "Fint"))
    Fz = F[:, 2].sum()
    B = len(d1)*sc.RHO0*sc.G*(math.pi/6*(d1**3)).mean()

    print("grains: max displacement %.3g d, mean speed %.3g m/s" %
          (disp.max()/sc.D, speed))
    print("fluid: level %.4f m, bottom pressure %.1f Pa, column %.1f Pa"
          " (%+.1f %%)" % (level, pBottom, pColumn,
                            100*(pBottom/pColumn - 1)))
    print("interaction force on the bed %.4e N, buoyancy %.4e N (%+.1f %%)"
          % (Fz, B, 100*(Fz/B - 1)))

    ok = True
    if disp.max() > 0.1*sc.D or speed > 2e-3:
        print("FAIL the bed moved")
        ok = False
    if abs(pBottom/pColumn - 1) > 0.1:
        print("FAIL bottom pressure off the column by more than 10 %")
        ok = False
    if abs(Fz/B - 1) > 0.1:
        print("FAIL interaction force off the buoyancy by more than 10 %")
        ok = False
    if ok:
        print("PASS bed at rest, bottom pressure = column within %.1f %%,"
              " force on the bed = buoyancy within %.1f %%"
              % (100*abs(pBottom/pColumn - 1), 100*abs(Fz/B - 1)))
        return 0
    return 1


if __name__ == "__main__":
    sys.exit(main(sys.argv[1]))
