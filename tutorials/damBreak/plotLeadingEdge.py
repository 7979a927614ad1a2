#!/usr/bin/python3
"""Surge front of the dam break against Martin & Moyce (1952).

Reads postProcessing/leadingEdge/<startTime>/sphLeadingEdge.dat (time,
front x from the back wall: the leadingEdge function object of
system/leadingEdge, fileName sphLeadingEdge), the gate removal time t0 from
constant/wallProperties and a, g from the case, and plots Z = x/a against
T = (t - t0) sqrt(2 g/a) with the experiment:

    Martin, J.C. & Moyce, W.J. (1952). An experimental study of the
    collapse of liquid columns on a rigid horizontal plane.  Phil. Trans.
    R. Soc. Lond. A 244, 312-324 (column height 2a, n^2 = 2), two
    digitisations in martinMoyce1952.csv (beside this script).

Prints the deviation (Z_sph - Z_exp)/Z_exp at T = 1, 2 and 2.5 against
both digitisations.  Exit status 0; 2 if the data are missing.
"""
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.environ.get("DEMPSPH_PROJECT_DIR") or
                                os.path.join(os.path.dirname(
                                    os.path.abspath(__file__)), "..", ".."),
                                "python"))
from dempsph import cli, dictionary, postProcessing         # noqa: E402

a = 0.2                         # column width, m (constant/sphProperties)
g = 9.81


def gateTime():
    """removeAt of the gate (constant/wallProperties, with what it
    includes)"""
    walls = dictionary.readDict("constant/wallProperties")
    return dictionary.scalar(dictionary.lookup(walls, "walls/gate/removeAt"))


def reference():
    here = os.path.dirname(os.path.abspath(__file__))
    candidates = [
        os.path.join(here, "martinMoyce1952.csv"),
    ]
    for c in candidates:
        if os.path.isfile(c):
            sets = {}
            for line in open(c):
                if line.startswith("#") or line.startswith("set"):
                    continue
                s, T, Z = line.strip().split(",")
                sets.setdefault(s, []).append((float(T), float(Z)))
            return {k: np.array(v) for k, v in sets.items()}, c
    return None, None


def main():
    cli.argumentParser(__doc__).parse_args()
    data = postProcessing.stacked(".", "leadingEdge", "sphLeadingEdge")
    if data is None:
        print("plotLeadingEdge: no postProcessing/leadingEdge data")
        return 2
    t0 = gateTime()
    T = (data[:, 0] - t0)*np.sqrt(2*g/a)
    Z = data[:, 1]/a
    keep = T >= 0
    T, Z = T[keep], Z[keep]

    ref, refFile = reference()
    if ref is None:
        print("plotLeadingEdge: Martin & Moyce data not found")
        return 2

    print("Dam break front, Z = x/a against T = t sqrt(2g/a), gate at t0 = %g s"
          % t0)
    print("Reference: Martin & Moyce (1952), %s" % refFile)
    print("%6s %9s %9s %9s %9s %9s" % ("T", "Z_sph", "Z_expC", "dev_C",
                                       "Z_expA", "dev_A"))
    for Tq in (1.0, 2.0, 2.5):
        if Tq > T.max():
            print("%6.2f  (not reached: run ends at T = %.2f)" % (Tq, T.max()))
            continue
        zs = np.interp(Tq, T, Z)
        row = "%6.2f %9.3f" % (Tq, zs)
        for s in ("C", "A"):
            r = ref[s]
            if r[:, 0].min() <= Tq <= r[:, 0].max():
                ze = np.interp(Tq, r[:, 0], r[:, 1])
                row += " %9.3f %+8.1f%%" % (ze, 100*(zs - ze)/ze)
            else:
                row += " %9s %9s" % ("-", "-")
        print(row)

    # Diagnostics that separate a time offset from a speed error: the
    # front speed dZ/dT over 1.5 <= T <= 2.5 (least squares, independent of
    # the time origin) and the time shift dT that best lays the SPH curve
    # on the experiment (set C points with 1 <= T <= 2.5).  Reported only;
    # the deviations above are unshifted.
    r = ref["C"]
    sel = (T >= 1.5) & (T <= 2.5)
    rsel = (r[:, 0] >= 1.5) & (r[:, 0] <= 2.5)
    if sel.sum() > 2 and rsel.sum() > 2:
        sSph = np.polyfit(T[sel], Z[sel], 1)[0]
        sExp = np.polyfit(r[rsel, 0], r[rsel, 1], 1)[0]
        print("Front speed dZ/dT over 1.5 <= T <= 2.5: SPH %.3f, experiment"
              " (set C) %.3f (%+.1f %%)" % (sSph, sExp, 100*(sSph - sExp)/sExp))
    fit = (r[:, 0] >= 1) & (r[:, 0] <= 2.5)
    if T.max() >= 2.5 and fit.sum() > 2:
        shifts = np.linspace(-0.5, 0.5, 1001)
        err = [np.sqrt(np.mean((np.interp(r[fit, 0] - d, T, Z)
                                - r[fit, 1])**2)) for d in shifts]
        k = int(np.argmin(err))
        print("Best time shift of the SPH curve onto set C (1 <= T <= 2.5):"
              " dT = %+.3f (rms %.3f in Z; %.3f unshifted)"
              % (shifts[k], err[k], err[len(shifts)//2]))

    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("plotLeadingEdge: matplotlib missing, no leadingEdge.png")
        return 0

    fig, ax = plt.subplots(figsize=(6, 4.5))
    ax.plot(T, Z, "-", color="C0", label="dempsphFoam SPH, dx = %s" % dxLabel())
    ax.plot(ref["C"][:, 0], ref["C"][:, 1], "o", mfc="none", color="k",
            label="Martin & Moyce (1952), digitised set C")
    ax.plot(ref["A"][:, 0], ref["A"][:, 1], "s", mfc="none", color="0.5",
            label="Martin & Moyce (1952), digitised set A")
    xmax = max(3.0, min(T.max(), 4))
    ax.set_xlim(0, xmax)
    zmax = max(Z[T <= xmax].max(),
               ref["C"][ref["C"][:, 0] <= xmax, 1].max(),
               ref["A"][ref["A"][:, 0] <= xmax, 1].max())
    ax.set_ylim(1, 1.05*zmax)
    ax.set_xlabel(r"$T = t\sqrt{2g/a}$")
    ax.set_ylabel(r"$Z = x/a$")
    ax.set_title("Dam break, column a x 2a: surge front")
    ax.grid(alpha=0.3)
    ax.legend(loc="upper left", fontsize=8)
    fig.tight_layout()
    fig.savefig("leadingEdge.png", dpi=120)
    print("Written leadingEdge.png")
    return 0


def dxLabel():
    dx = dictionary.readDict("constant/sphProperties").get("dx")
    if dx is None:
        return "?"
    return "a/%g" % round(a/dictionary.scalar(dx))


if __name__ == "__main__":
    sys.exit(main())
