#!/usr/bin/python3
"""Leading edges of the water and of the beads versus time after the gate
starts to rise: fronts.png and fronts.dat (columns t, water, beads in m).

The fronts are the 99.5 % quantiles of x (centre + half a spacing for the
water, + the radius for the beads) written by the leadingEdge function
objects fluidFront and grainsFront of system/controlDict (fileName
particleFront: postProcessing/<name>/<startTime>/particleFront.dat); the
maxima are drawn thin.

Also prints what the tutorial README quotes: the fronts every 0.025 s, when
each reaches the end wall, the front speeds, the shares of beads and water
past the gate at the written times, the bed profile at the last one, and
the largest fluid speed and density of the log."""
import os
import re
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.environ.get("DEMPSPH_PROJECT_DIR") or
                                os.path.join(os.path.dirname(
                                    os.path.abspath(__file__)), "..", ".."),
                                "python"))
from dempsph import cli, postProcessing                     # noqa: E402
from dempsph.fields import readField, timeDirs              # noqa: E402


def load(name):
    a = postProcessing.stacked(".", name, "particleFront")
    if a is None:
        sys.exit("no postProcessing/%s: did the dam break run with its"
                 " function objects?" % name)
    return a


def summary(w, g, gateX=0.05, endX=0.2):
    print("\n  t (s)   water front (cm)   beads front (cm)")
    for t in np.arange(0.025, w[-1, 0] + 1e-9, 0.025):
        print("  %.3f   %6.1f             %6.1f"
              % (t, 100*np.interp(t, w[:, 0], w[:, 2]),
                 100*np.interp(t, g[:, 0], g[:, 2])))
    for name, a in (("water", w), ("beads", g)):
        at = a[a[:, 2] >= endX - 0.005, 0]
        t6 = np.interp(0.06, a[:, 2], a[:, 0]) if a[:, 2].max() > 0.06 else 0
        t16 = np.interp(0.16, a[:, 2], a[:, 0]) if a[:, 2].max() > 0.16 else 0
        print("  %s: at the end wall (x > %.1f cm) from t = %s; front speed"
              " 6 -> 16 cm: %s"
              % (name, 100*(endX - 0.005),
                 "%.3f s" % at[0] if len(at) else "(not reached)",
                 "%.2f m/s" % (0.1/(t16 - t6)) if t16 > t6 > 0 else "-"))
    times = [d for _, d in timeDirs(".", "grains")]
    print("\n  t (s)   beads past the gate   water past the gate")
    for d in times:
        xg = readField(os.path.join(d, "grains", "positions"))
        xf = readField(os.path.join(d, "fluid", "positions"))
        mf = readField(os.path.join(d, "fluid", "mass"))
        print("  %-6s  %5.1f %%               %5.1f %%"
              % (d, 100*np.mean(xg[:, 0] > gateX),
                 100*mf[xf[:, 0] > gateX].sum()/mf.sum()))
    if times:
        d = times[-1]
        xg = readField(os.path.join(d, "grains", "positions"))
        edges = np.arange(0, endX + 1e-9, 0.025)
        prof = []
        for a, b in zip(edges[:-1], edges[1:]):
            z = xg[(xg[:, 0] >= a) & (xg[:, 0] < b), 2]
            prof.append("%.1f" % (100*np.quantile(z, 0.95)) if len(z) else "-")
        print("  bed height at t = %s (95 %% quantile per 2.5 cm of x, cm):"
              " %s" % (d, ", ".join(prof)))
    if os.path.isfile("log.dempsphFoam"):
        u, r = [], []
        for line in open("log.dempsphFoam"):
            m = re.search(r"max \|U\| ([0-9.e+-]+), rho/\(eps rho0\)"
                          r" ([0-9.e+-]+) \.\. ([0-9.e+-]+)", line)
            if m:
                u.append(float(m.group(1)))
                r.append((float(m.group(2)), float(m.group(3))))
        if u:
            r = np.array(r)
            print("  fluid at the write times: max |U| %.2f m/s, rho/(eps"
                  " rho0) %.3f .. %.3f" % (max(u), r[:, 0].min(), r[:, 1].max()))


def main():
    cli.argumentParser(__doc__).parse_args()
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
    summary(w, g)


if __name__ == "__main__":
    main()
