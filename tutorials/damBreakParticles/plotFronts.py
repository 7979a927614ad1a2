#!/usr/bin/python3
"""Leading edges of the water and of the beads versus time after the gate
starts to rise: fronts.png and fronts.dat (columns t, water, beads in m).

The fronts are the 99.5 % quantiles of x (centre + half a spacing for the
water, + the radius for the beads) written by the particleFront function
objects; the maxima are drawn thin."""
import os
import sys

import numpy as np


def load(name):
    d = os.path.join("postProcessing", name)
    if not os.path.isdir(d):
        sys.exit("no %s: did the dam break run with its function objects?" % d)
    rows = []
    for sub in sorted(os.listdir(d), key=float):
        f = os.path.join(d, sub, "particleFront.dat")
        if os.path.isfile(f):
            rows.append(np.loadtxt(f, comments="#", ndmin=2))
    a = np.vstack(rows)
    return a[np.argsort(a[:, 0])]


def main():
    w = load("fluidFront")
    g = load("grainsFront")
    t = w[:, 0]
    gq = np.interp(t, g[:, 0], g[:, 2])
    np.savetxt("fronts.dat", np.column_stack([t, w[:, 2], gq]),
               header="t (s)  water front (m)  beads front (m)")

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(6, 4.2))
    ax.plot(w[:, 0], 100*w[:, 2], "b-", label="water (99.5 % quantile)")
    ax.plot(w[:, 0], 100*w[:, 1], "b-", lw=0.5, alpha=0.5, label="water (max)")
    ax.plot(g[:, 0], 100*g[:, 2], "r-", label="beads (99.5 % quantile)")
    ax.plot(g[:, 0], 100*g[:, 1], "r-", lw=0.5, alpha=0.5, label="beads (max)")
    ax.axhline(5, color="k", lw=0.5, ls=":")
    ax.axhline(20, color="k", lw=0.5, ls=":")
    ax.set_xlabel("time after the gate starts rising (s)")
    ax.set_ylabel("leading edge x (cm)")
    ax.set_title("Two-phase dam break: 200 g glass beads (2.7 mm) in water")
    ax.legend(loc="lower right", fontsize=8)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig("fronts.png", dpi=120)
    print("fronts.png: water front %.1f cm, beads front %.1f cm at t = %.3f s"
          % (100*w[-1, 2], 100*gq[-1], t[-1]))


if __name__ == "__main__":
    main()
