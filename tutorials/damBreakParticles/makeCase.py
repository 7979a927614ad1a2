#!/usr/bin/python3
"""Geometry and dictionaries of the two-phase dam break (Sun et al. 2013,
as set up in Markauskas, Kruggel-Emden & Scherer):

  - tank 20 x 10 x 15 cm (x length, y width, z up), open top: tank.stl;
  - vertical gate at x = 5 cm: gate.stl (a plate through the whole
    width and above the tank); the smaller section is 5 x 10 cm;
  - 200 g of glass beads d = 2.7 mm (7762 spheres), water rho0 = 1000,
    mu = 0.001, h = 5.4 mm, spacing h/1.3 = 4.154 mm: 12 x 24 lattice
    points across the section, 24 layers from the floor (6912 SPH
    particles through bed and water, their masses times the fluid fraction:
    415 cm3 of water, the paper's 5870 particles would be 421 cm3).

Three cases are written:
  pour/     the beads poured dry into the section (DEM only), gate closed;
  settle/   the poured bed (copied to 0/ at rest by Allrun) with the water on
            a lattice through it and above, scaled by the beads' fluid
            fraction (a mixture at rest); fluid damped, then free;
  .         the dam break: starts from settle's last state (copied to 0/ by
            Allrun), the gate rises at 0.68 m/s (linearMotion).

    makeCase.py          (run from this folder; Allrun calls it)
    makeCase.py -grainsAtRest pour/<time>/grains settle/0/grains
"""
import math
import os
import sys

sys.path.insert(0, os.path.join(os.environ.get("DEMPSPH_PROJECT_DIR") or
                                os.path.join(os.path.dirname(
                                    os.path.abspath(__file__)), "..", ".."),
                                "python"))
from dempsph import cli                                     # noqa: E402
from dempsph.dictionary import writeDict as write_dict      # noqa: E402
from dempsph.fields import grainsAtRest                     # noqa: E402
from dempsph.stl import box, plateX, writeStl               # noqa: E402


TANK = (0.20, 0.10, 0.15)
GATE_X = 0.05
H = 0.0054
DX = H/1.3
D = 0.0027
RHO_P = 2500.0
N_BEADS = 7762
M_BEAD = RHO_P*math.pi/6*D**3
LAYERS = 24                 # water lattice from the floor: level 9.97 cm
BED_TOP = 0.058             # top of the pouring region of the beads
T_POUR = 0.4                # dry pour of the beads (DEM only)
T_SETTLE = 0.15             # the mixture at rest, damped throughout (the
T_DAMP = T_SETTLE           # SPH alone grows noise at rest once undamped)
T_BREAK = 0.3
GATE_SPEED = 0.68
G = 9.81


def geometry(case):
    tri = os.path.join(case, "constant", "triSurface")
    writeStl(os.path.join(tri, "tank.stl"),
             [("tank", box((0, 0, 0), TANK, openTop=True))])
    writeStl(os.path.join(tri, "gate.stl"),
             [("gate", plateX(GATE_X, -0.01, TANK[1] + 0.01, 0,
                              TANK[2] + 0.01))])


def common(case, endTime, writeInterval, functions):
    c = lambda *p: os.path.join(case, *p)
    write_dict(c("system", "controlDict"), """\
application     dempsphFoam;
startFrom       latestTime;
startTime       0;
stopAt          endTime;
endTime         %g;
deltaT          1e-5;
writeControl    adjustableRunTime;
writeInterval   %g;
purgeWrite      0;
writeFormat     ascii;
writePrecision  10;
writeCompression off;
timeFormat      general;
timePrecision   6;
runTimeModifiable false;
adjustTimeStep  yes;
maxDeltaT       1e-3;

functions
{
%s
}

// The quick mode's endTime and writeInterval (Allrun -test; Allclean
// removes it)
#includeIfPresent "controlDict.Allrun"
""" % (endTime, writeInterval, functions))
    write_dict(c("constant", "g"), """\
dimensions      [0 1 -2 0 0 0 0];
value           (0 0 -%g);
""" % G, cls="uniformDimensionedVectorField")
    write_dict(c("constant", "couplingProperties"), """\
dragModel       diFelice;       // Di Felice (1994), as the paper
epsMin          0.3;
""")


def sph(case, settle):
    nx = int(round(GATE_X/DX))
    ny = int(round(TANK[1]/DX))
    top = (LAYERS + 0.25)*DX
    initial = """
// Water on a lattice through the poured bed and above it, in the smaller
// section: each particle's mass and density times the beads' fluid
// fraction at the start (a mixture at rest: uniform volume dx^3, the
// pure-water hydrostatic pressure in the pores)
initialFluid
{
    fluidFractionFromGrains true;
    water
    {
        type        box;
        min         (0 0 0);
        max         (%.10g %.10g %.10g);
        hydrostatic true;
    }
}
""" % ((nx + 0.25)*DX, (ny + 0.25)*DX, top)
    damping = """
// Settling: the fluid's velocity relaxes until the dam break starts
damping         { endTime %g; timeScale 0.01; }
""" % T_DAMP
    write_dict(os.path.join(case, "constant", "sphProperties"), """\
kernel          cubicSpline;
dx              %.10g;       // h/1.3
hdx             1.3;            // h = 5.4 mm
rho0            1000;
nu              1e-6;           // mu = 0.001 Pa s
gamma           1;              // as the paper (Gao & Herbst, Morris)
maxVelocity     1.5;            // c = 15 m/s
xsph            0.5;
wallForce       { D %g; }       // 5 g H
pressureGradient fluidDensity;  // consistent for eps < 1 (fluidDensity.H)
%s%s""" % (DX, 5*G*0.1, damping if settle else "", initial if settle else ""))


def dem(case, settle):
    inject = """
// 200 g of glass beads poured into the smaller section (7762 spheres)
injection
{
    beads
    {
        region      { type box; min (%g %g %g); max (%g %g %g); }
        composition { glass 1; }
        dMin        %g;
        dMax        %g;
        chunks      ((0 %.10g));
        maxAttempts 10000;
    }
}
""" % (0.5*D, 0.5*D, 0.5*D, GATE_X - 0.5*D, TANK[1] - 0.5*D, BED_TOP, D, D,
       (N_BEADS - 0.5)*M_BEAD)
    write_dict(os.path.join(case, "constant", "demProperties"), """\
normalModel         hertz;
dampingModel        tsuji;
tangentialModel     mindlin;
materials
{
    // Sun et al. (2013): E = 100 MPa, nu = 0.2, e = 0.9, mu = 0.2
    glass { E 1e8; nu 0.2; e 0.9; mu 0.2; rho %g; }
    wall  { E 1e8; nu 0.2; e 0.9; mu 0.2; rho 7800; }
}
domain { min (-0.01 -0.01 -0.01); max (%g %g %g); }
%s""" % (RHO_P, TANK[0] + 0.01, TANK[1] + 0.01, TANK[2] + 0.05,
         inject if settle else ""))


def walls(case, moving):
    motion = """
        // Lifted at 0.68 m/s from the start of the dam break
        solidBodyMotionFunction linearMotion;
        velocity    (0 0 %g);""" % GATE_SPEED
    write_dict(os.path.join(case, "constant", "wallProperties"), """\
walls
{
    // Open tank 20 x 10 x 15 cm
    tank
    {
        file        "tank.stl";
        material    wall;
    }
    // The dam at x = 5 cm
    gate
    {
        file        "gate.stl";
        material    wall;%s
    }
}
""" % (motion if moving else ""))


FRONTS = """\
    // Leading edges along x, from the back wall (x = 0)
    fluidFront
    {
        type            leadingEdge;
        libs            (dempsphFunctionObjects);
        fileName        particleFront;  // read by plotFronts.py
        cloud           fluid;
        direction       (1 0 0);
        origin          (0 0 0);
        quantile        0.995;      // 0.5 % of the particles may be ahead
        writeControl    timeStep;
        writeInterval   20;
    }
    grainsFront
    {
        type            leadingEdge;
        libs            (dempsphFunctionObjects);
        fileName        particleFront;  // read by plotFronts.py
        cloud           grains;
        direction       (1 0 0);
        origin          (0 0 0);
        quantile        0.995;
        writeControl    timeStep;
        writeInterval   20;
    }"""


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    pour = os.path.join(here, "pour")
    settle = os.path.join(here, "settle")
    # pour/: the beads alone (no sphProperties, no coupling)
    geometry(pour)
    common(pour, T_POUR, T_POUR, "")
    os.remove(os.path.join(pour, "constant", "couplingProperties"))
    dem(pour, True)
    walls(pour, False)
    for case, s in ((settle, True), (here, False)):
        geometry(case)
        common(case, T_SETTLE if s else T_BREAK, 0.05 if s else 0.02,
               "" if s else FRONTS)
        sph(case, s)
        dem(case, False)
        walls(case, not s)


if __name__ == "__main__":
    p = cli.argumentParser(__doc__)
    p.add_argument("-grainsAtRest", nargs=2, metavar=("src", "dst"),
                   help="the grains of the time folder src (pour/<time>/"
                   "grains) as a bed at rest in dst (settle/0/grains)")
    args = p.parse_args()
    if args.grainsAtRest:
        grainsAtRest(*args.grainsAtRest)
    else:
        main()
