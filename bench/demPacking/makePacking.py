#!/usr/bin/env python3
"""Case of N glass beads (d = 2.7 mm) resting as a simple cubic lattice in a
box of STL walls (each bead presses lightly on its six neighbours: the
coordination of a settled random packing), for the DEM throughput benchmark.

Usage: makePacking.py <case> <N> <steps>
Writes <case>/{system/controlDict, constant/{g,demProperties,wallProperties,
triSurface/box.stl}, 0/grains/{positions,d}}; the run makes <steps> DEM steps.
"""
import math
import os
import sys

case, N, steps = sys.argv[1], int(sys.argv[2]), int(sys.argv[3])
d = 2.7e-3
nz = max(4, int(round((N / 1.5) ** (1.0 / 3.0) * 1.0)))     # layers
nx = int(math.ceil(math.sqrt(N / nz)))
L, H = nx * d * (1 - 5e-5), 2 * nz * d

for sub in ("system", "constant/triSurface", "0/grains"):
    os.makedirs(os.path.join(case, sub), exist_ok=True)


def header(cls, obj):
    return ("FoamFile { version 2.0; format ascii; class %s; object %s; }\n"
            % (cls, obj))


# A DEM step of this packing is the Rayleigh step (the beads are at rest):
# 0.2 t_R, t_R = pi R sqrt(rho/G)/(0.1631 nu + 0.8766)
G = 1e8 / (2 * 1.2)
dt = 0.2 * math.pi * 0.5 * d * math.sqrt(2500 / G) / (0.1631 * 0.2 + 0.8766)
outer = 20
with open(os.path.join(case, "system/controlDict"), "w") as f:
    f.write(header("dictionary", "controlDict"))
    f.write("application dempsphFoam; startFrom startTime; startTime 0;\n"
            "stopAt endTime; endTime %.10g; deltaT %.10g; adjustTimeStep no;\n"
            "writeControl timeStep; writeInterval %d; purgeWrite 0;\n"
            "writeFormat binary; writePrecision 8; timeFormat general;\n"
            "timePrecision 8; runTimeModifiable false;\n"
            % (outer * (steps // outer) * dt * 0.999999,
               (steps // outer) * dt * 0.999999, outer))
with open(os.path.join(case, "constant/g"), "w") as f:
    f.write(header("uniformDimensionedVectorField", "g"))
    f.write("dimensions [0 1 -2 0 0 0 0]; value (0 0 -9.81);\n")
with open(os.path.join(case, "constant/wallProperties"), "w") as f:
    f.write(header("dictionary", "wallProperties"))
    f.write('walls { box { file "box.stl"; material steel; } }\n')
with open(os.path.join(case, "constant/demProperties"), "w") as f:
    f.write(header("dictionary", "demProperties"))
    f.write("normalModel hertz; dampingModel tsuji; tangentialModel mindlin;\n"
            "materials\n{\n"
            "    glass { E 1e8; nu 0.2; e 0.9; mu 0.2; rho 2500; }\n"
            "    steel { E 2e11; nu 0.3; e 0.9; mu 0.2; }\n}\n"
            "writeVTK no;\n")

c = [(0, 0, 0), (L, 0, 0), (L, L, 0), (0, L, 0),
     (0, 0, H), (L, 0, H), (L, L, H), (0, L, H)]
quads = [(0, 3, 2, 1), (0, 1, 5, 4), (2, 3, 7, 6), (1, 2, 6, 5), (0, 4, 7, 3)]
with open(os.path.join(case, "constant/triSurface/box.stl"), "w") as f:
    f.write("solid box\n")
    for q in quads:
        for t in ((q[0], q[1], q[2]), (q[0], q[2], q[3])):
            f.write("facet normal 0 0 0\nouter loop\n")
            for i in t:
                f.write("vertex %.10g %.10g %.10g\n" % c[i])
            f.write("endloop\nendfacet\n")
    f.write("endsolid box\n")

# Spacing a little below d: every bead presses on its six neighbours (and
# the walls), as in a packing at rest
s = d * (1 - 5e-5)
pts = []
for k in range(nz):
    for j in range(nx):
        for i in range(nx):
            if len(pts) < N:
                pts.append(((i + 0.5) * s, (j + 0.5) * s, (k + 0.5) * s))
with open(os.path.join(case, "0/grains/positions"), "w") as f:
    f.write(header("vectorField", "positions"))
    f.write("%d\n(\n" % len(pts))
    for p in pts:
        f.write("(%.10g %.10g %.10g)\n" % p)
    f.write(")\n")
with open(os.path.join(case, "0/grains/d"), "w") as f:
    f.write(header("scalarField", "d"))
    f.write("%d{%.10g}\n" % (len(pts), d))
print("%d beads, %d x %d x %d lattice, box %.1f x %.1f mm, DEM step %.3g s"
      % (len(pts), nx, nx, nz, 1e3 * L, 1e3 * L, dt))
