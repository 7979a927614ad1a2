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
        formula), mass eps_a rho0 dx^3 and the superficial density
        eps_a rho(p) of the hydrostatic pressure p = rho0 g (H - z): the
        fluid's option initialFluid { fluidFractionFromGrains true; }
        (environment PRESSURE_GRADIENT picks the sphProperties
        pressureGradient, default fluidDensity).
"""
import math
import os
import sys


sys.path.insert(0, os.path.join(os.environ.get("DEMPSPH_PROJECT_DIR") or
                                os.path.join(os.path.dirname(
                                    os.path.abspath(__file__)), "../../.."),
                                "python"))
from dempsph.dictionary import writeDict  # noqa: E402
from dempsph.fields import grainsAtRest, readField, latestTime  # noqa: E402
from dempsph.stl import box, writeStl  # noqa: E402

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
PRESSURE = os.environ.get("PRESSURE_GRADIENT", "fluidDensity")
T_BED = 0.45           # pouring and settling of the dry bed (at rest by 0.35 s)
T_WET = 0.12           # coupled run
T_SETTLE = 0.1          # of which the fluid is damped


def common(case, endTime, writeInterval, pour):
    c = lambda *p: os.path.join(case, *p)
    writeDict(c("system", "controlDict"), """\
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
    writeDict(c("constant", "g"), """\
dimensions      [0 1 -2 0 0 0 0];
value           (0 0 -%g);
""" % G, cls="uniformDimensionedVectorField")
    writeStl(c("constant", "triSurface", "tank.stl"),
             [("tank", box((0, 0, 0), (L, L, 2*H), openTop=True))])
    writeDict(c("constant", "wallProperties"), """\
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
    writeDict(c("constant", "demProperties"), """\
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


def fluid(case, bedCase):
    name = latestTime(bedCase, "grains")
    src = os.path.join(bedCase, name, "grains")
    xg = readField(os.path.join(src, "positions")).reshape(-1, 3)

    common(case, T_WET, 0.02, False)
    c = lambda *p: os.path.join(case, *p)

    # Grains at rest from t = 0 (contact springs restart from zero)
    ng = grainsAtRest(src, c("0", "grains"))

    # Fluid lattice through bed and water, scaled by the grains' fluid
    # fraction at the start (initialFluid fluidFractionFromGrains): uniform
    # volume V = dx^3, m_a = eps_a rho0 dx^3, rhoBar_a = eps_a rho(p) with
    # the pure-fluid hydrostatic p = rho0 g (H - z)
    writeDict(c("constant", "sphProperties"), """\
kernel          cubicSpline;
dx              %.15g;
hdx             1.3;
rho0            %g;
nu              1e-6;
gamma           1;
c               %g;
xsph            0.5;
wallForce       { D %g; }
pressureGradient %s;
initialFluid
{
    fluidFractionFromGrains true;
    water
    {
        type        box;
        min         (0 0 0);
        max         (%.15g %.15g %.15g);
        hydrostatic true;
    }
}
// Let the start relax with the fluid damped first, as the paper lets its
// mixtures settle; the check is on the undamped rest of the run
damping         { endTime %g; timeScale 0.01; }
""" % (DX, RHO0, C, 5*G*H, PRESSURE, L, L, H, T_SETTLE))
    writeDict(c("constant", "couplingProperties"), """\
dragModel       diFelice;
epsMin          %g;
""" % EPS_MIN)
    print("bed of %d grains (top %.4f m), fluid lattice %d x %d x %d"
          % (ng, xg[:, 2].max() + 0.5*D, NX, NX, NZ))


if __name__ == "__main__":
    if sys.argv[1] == "bed":
        bed(sys.argv[2])
    else:
        fluid(sys.argv[2], sys.argv[3])
