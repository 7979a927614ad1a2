#!/usr/bin/python3
"""Packing fraction of the poured beads against time (tutorial demPacking).

Reads <time>/grains/{positions,d} of every time folder of the case, takes
the solid volume fraction of a measurement box in the core of the bed (three
diameters from the side walls, two from the floor and from the final top of
the bed), the kinetic energy from log.dempsphFoam,
and writes packingFraction.dat and packingFraction.png.

Usage: packingFraction.py [case]  (default: the current folder)
"""
import os
import re
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.environ.get("DEMPSPH_PROJECT_DIR") or
                                os.path.join(os.path.dirname(
                                    os.path.abspath(__file__)), "..", ".."),
                                "python"))
from dempsph import cli                                     # noqa: E402
from dempsph.fields import readField, timeDirs              # noqa: E402


def solid_fraction(x, d, lo, hi, n_samples=400, seed=0):
    """Volume of the spheres inside the box [lo, hi] / box volume, each
    sphere sampled by a fixed set of points (exact for spheres fully in)."""
    rng = np.random.default_rng(seed)
    u = rng.normal(size=(n_samples, 3))
    u /= np.linalg.norm(u, axis=1)[:, None]
    u *= rng.random(n_samples)[:, None] ** (1.0 / 3.0)   # uniform in ball
    r = 0.5 * d
    near = np.all((x + r[:, None] > lo) & (x - r[:, None] < hi), axis=1)
    vol = 0.0
    for xi, ri in zip(x[near], r[near]):
        pts = xi + ri * u
        inside = np.all((pts >= lo) & (pts <= hi), axis=1).mean()
        vol += inside * np.pi / 6 * (2 * ri) ** 3
    return vol / np.prod(np.array(hi) - np.array(lo))


def main():
    p = cli.argumentParser(__doc__)
    cli.addCase(p, positional=True)
    case = p.parse_args().case
    L = 0.04                                     # box width (box.stl)
    times = timeDirs(case, os.path.join("grains", "positions"))
    if not times:
        sys.exit("packingFraction.py: no time folders with grains")

    # Bed height at the end: the mean height of the top layer
    x_end = readField(os.path.join(case, times[-1][1], "grains", "positions"))
    d_end = readField(os.path.join(case, times[-1][1], "grains", "d"))
    dm = float(np.mean(d_end))
    top = float(np.percentile(x_end[:, 2], 98)) if len(x_end) else 0.0
    # Measurement box: three diameters from the side walls, two from the
    # floor and the top of the bed (thin beds: the whole height)
    if top > 6 * dm:
        zlo, zhi = 2 * dm, top - 2 * dm
    else:
        zlo, zhi = 0.0, max(top, dm)
    lo = np.array([3 * dm, 3 * dm, zlo])
    hi = np.array([L - 3 * dm, L - 3 * dm, zhi])

    rows = []
    for t, name in times:
        x = readField(os.path.join(case, name, "grains", "positions"))
        d = readField(os.path.join(case, name, "grains", "d"))
        if x.size == 0:
            rows.append((t, 0, 0.0))
            continue
        x = x.reshape(-1, 3)
        d = np.broadcast_to(d, (len(x),))
        rows.append((t, len(x), solid_fraction(x, d, lo, hi)))

    # Kinetic energy from the solver log (printed at each write)
    ke = []
    log = os.path.join(case, "log.dempsphFoam")
    if os.path.isfile(log):
        pending = None
        for line in open(log):
            m = re.match(r"Grains: .*kinetic energy (\S+) J", line)
            if m:
                pending = float(m.group(1))
            m = re.match(r"Time = (\S+)\s+deltaT", line)
            if m and pending is not None:
                ke.append((float(m.group(1)), pending))
                pending = None

    with open(os.path.join(case, "packingFraction.dat"), "w") as f:
        f.write("# measurement box %s - %s m\n" % (lo.tolist(), hi.tolist()))
        f.write("# time  grains  packingFraction\n")
        for t, n, phi in rows:
            f.write("%g %d %.5f\n" % (t, n, phi))

    print("final: %d grains, packing fraction %.4f in the core of the bed"
          " (bed height %.1f mm)" % (rows[-1][1], rows[-1][2], 1e3 * top))
    if ke:
        kmax = max(k for _, k in ke)
        print("kinetic energy: peak %.3g J, final %.3g J (ratio %.2g)"
              % (kmax, ke[-1][1], ke[-1][1] / kmax if kmax > 0 else 0))

    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("no matplotlib: plot skipped")
        return
    fig, ax = plt.subplots(1, 2, figsize=(10, 4))
    tt = [r[0] for r in rows]
    ax[0].plot(tt, [r[2] for r in rows], "o-", ms=3)
    ax[0].axhline(0.64, ls="--", c="gray", lw=0.8)
    ax[0].axhline(0.55, ls=":", c="gray", lw=0.8)
    ax[0].text(tt[0], 0.645, "random close packing", fontsize=8, c="gray")
    ax[0].text(tt[0], 0.555, "random loose packing", fontsize=8, c="gray")
    ax[0].set_xlabel("time [s]")
    ax[0].set_ylabel("packing fraction")
    ax[0].set_ylim(0, 0.7)
    ax[0].set_title("glass beads, d = 2.7 mm, core of the bed")
    if ke:
        ax[1].semilogy([k[0] for k in ke], [max(k[1], 1e-30) for k in ke])
        ax[1].set_xlabel("time [s]")
        ax[1].set_ylabel("kinetic energy [J]")
        ax[1].set_title("translational + rotational")
    fig.tight_layout()
    fig.savefig(os.path.join(case, "packingFraction.png"), dpi=120)
    print("wrote packingFraction.png, packingFraction.dat")


if __name__ == "__main__":
    main()
