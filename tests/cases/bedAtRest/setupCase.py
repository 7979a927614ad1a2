#!/usr/bin/python3
"""The bedAtRest case, in two stages.

    setupCase.py bed CASE
        A dry DEM case: 1000 glass beads (d = 3 mm) poured into a 4.3 x 4.3 cm
        tank settle into a random bed (no fluid).

    setupCase.py fluid CASE BEDCASE
        The coupled case: the settled bed of BEDCASE's latest time (at rest)
        and water up to H = 4.3 cm.  The fluid fills the pores as an SPH
        mixture in equilibrium: on a lattice of spacing dx through bed and
        water, each fluid particle gets the fluid fraction of the grains in
        its kernel, eps_a = max(1 - sum_i V_i W_ai, 0.3) (the coupling's own
        formula, written out here independently), mass eps_a rho0 dx^3 and
        the superficial density eps_a rho(p) of the hydrostatic pressure
        p = rho0 g (H - z).
"""
import math
import os
import sys

import numpy as np

here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(here, "..", "couplingTools"))
from caseTools import write_dict, box_stl, read_field, time_dirs  # noqa

H_SPH = 0.004           # smoothing length
DX = H_SPH/1.3
NX = 14                 # lattice spacings across the tank
NZ = 14                 # lattice spacings of water
L = NX*DX               # tank width
H = NZ*DX               # water level
D = 0.003
RHO_P = 2500.0
N_GRAINS = 1000
RHO0 = 1000.0
C = 10.0                # speed of sound (maxVelocity 1)
G = 9.81
EPS_MIN = 0.3
T_BED = 0.25            # pouring and settling of the dry bed
T_WET = 0.2             # coupled run
T_SETTLE = 0.1          # of which the fluid is damped


def common(case, endTime, writeInterval, pour):
    c = lambda *p: os.path.join(case, *p)
    write_dict(c("system", "controlDict"), """\
application     dempsphFoam;
startFrom       latestTime;
startTime       0;
stopAt          endTime;
endTime         %g;
deltaT          1e-4;
writeControl    adjustableRunTime;
writeInterval   %g;
purgeWrite      0;
writeFormat     ascii;
writePrecision  17;
writeCompression off;
timeFormat      general;
timePrecision   6;
runTimeModifiable false;
adjustTimeStep  yes;
maxDeltaT       1e-3;
functions       {}
""" % (endTime, writeInterval))
    write_dict(c("constant", "g"), """\
dimensions      [0 1 -2 0 0 0 0];
value           (0 0 -%g);
""" % G, cls="uniformDimensionedVectorField")
    box_stl(c("constant", "triSurface", "tank.stl"), "tank", (0, 0, 0),
            (L, L, 2*H), open_top=True)
    write_dict(c("constant", "wallProperties"), """\
walls
{
    tank
    {
        file        "tank.stl";
        material    wall;
    }
}
""")
    # Glass beads: low restitution so that the poured bed comes to rest
    injection = """\
injection
{
    pour
    {
        region      { type box; min (%g %g %g); max (%g %g %g); }
        composition { glass 1; }
        dMin        %g;
        dMax        %g;
        chunks      ((0 %.10g));
    }
}
""" % (0.5*D, 0.5*D, 0.5*D, L - 0.5*D, L - 0.5*D, 2*H - 0.5*D, D, D,
       (N_GRAINS - 0.5)*RHO_P*math.pi/6*D**3)
    write_dict(c("constant", "demProperties"), """\
normalModel         hertz;
dampingModel        tsuji;
tangentialModel     mindlin;
materials
{
    glass { E 1e8; nu 0.2; e 0.3; mu 0.5; rho %g; }
    wall  { E 1e8; nu 0.3; e 0.3; mu 0.5; rho 7800; }
}
domain { min (-0.01 -0.01 -0.01); max (%g %g %g); }
%s""" % (RHO_P, L + 0.01, L + 0.01, 2*H + 0.01, injection if pour else ""))


def bed(case):
    common(case, T_BED, T_BED, True)


def W(r, h):
    q = r/h
    a = 1/(math.pi*h**3)
    return a*np.where(q < 1, 1 - 1.5*q**2 + 0.75*q**3,
                      np.where(q < 2, 0.25*(2 - q)**3, 0.0))


def fluid(case, bedCase):
    t, name = [tn for tn in time_dirs(bedCase)
               if os.path.isdir(os.path.join(bedCase, tn[1], "grains"))][-1]
    src = os.path.join(bedCase, name, "grains")
    xg = read_field(os.path.join(src, "positions")).reshape(-1, 3)
    dg = read_field(os.path.join(src, "d"))
    ng = len(dg)

    common(case, T_WET, 0.02, False)
    c = lambda *p: os.path.join(case, *p)

    # Grains at rest from t = 0 (contact springs restart from zero)
    g0 = c("0", "grains")
    os.makedirs(g0, exist_ok=True)
    for f in ("positions", "d", "rho", "species", "id"):
        with open(os.path.join(src, f)) as fi, \
                open(os.path.join(g0, f), "w") as fo:
            fo.write(fi.read().replace('"%s/' % name, '"0/'))
    vec0 = "%d\n(\n%s)\n" % (ng, "(0 0 0)\n"*ng)
    for f in ("U", "omega"):
        write_dict(os.path.join(g0, f), vec0, cls="vectorField")

    # Fluid lattice through bed and water
    k = (np.arange(NX) + 0.5)*DX
    kz = (np.arange(NZ) + 0.5)*DX
    X, Y, Z = np.meshgrid(k, k, kz, indexing="ij")
    xf = np.stack([X.ravel(), Y.ravel(), Z.ravel()], axis=1)
    Vg = math.pi/6*dg**3
    solid = np.zeros(len(xf))
    for a0 in range(0, len(xf), 256):
        r = np.linalg.norm(xf[a0:a0 + 256, None, :] - xg[None, :, :], axis=2)
        solid[a0:a0 + 256] = (W(r, H_SPH)*Vg[None, :]).sum(axis=1)
    eps = np.maximum(1 - solid, EPS_MIN)
    p = RHO0*G*(H - xf[:, 2])
    rho = eps*RHO0*(1 + p/(RHO0*C**2))     # gamma = 1
    mass = eps*RHO0*DX**3

    f0 = c("0", "fluid")
    n = len(xf)
    write_dict(os.path.join(f0, "positions"), "%d\n(\n%s)\n" % (n, "".join(
        "(%.17g %.17g %.17g)\n" % tuple(x) for x in xf)), cls="vectorField")
    write_dict(os.path.join(f0, "U"), "%d\n(\n%s)\n" % (n, "(0 0 0)\n"*n),
               cls="vectorField")
    for nm, v in (("rho", rho), ("mass", mass), ("eps", eps)):
        write_dict(os.path.join(f0, nm), "%d\n(\n%s)\n" % (n, "".join(
            "%.17g\n" % s for s in v)), cls="scalarField")

    write_dict(c("constant", "sphProperties"), """\
kernel          cubicSpline;
dx              %.15g;
hdx             1.3;
rho0            %g;
nu              1e-6;
gamma           1;
c               %g;
xsph            0.5;
wallForce       { D %g; }
// The hand-made mixture is an equilibrium of the continuous equations,
// not of their SPH discretisation (the pressure term has errors where eps
// changes over a kernel, at the top of the bed and the walls): it relaxes
// with the fluid damped first, as the paper lets its mixtures settle
damping         { endTime %g; timeScale 0.01; }
""" % (DX, RHO0, C, 5*G*H, T_SETTLE))
    write_dict(c("constant", "couplingProperties"), """\
dragModel       diFelice;
epsMin          %g;
""" % EPS_MIN)
    print("bed of %d grains (top %.4f m), %d fluid particles, eps %.3f..%.3f"
          % (ng, xg[:, 2].max() + 0.5*D, n, eps.min(), eps.max()))


if __name__ == "__main__":
    if sys.argv[1] == "bed":
        bed(sys.argv[2])
    else:
        fluid(sys.argv[2], sys.argv[3])
