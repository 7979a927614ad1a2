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
import re

HEADER = """/*--------------------------------*- C++ -*----------------------------------*\\
| =========                 |                                                 |
| \\\\      /  F ield         | dempsphFoam: DEM-SPH particle solver            |
|  \\\\    /   O peration     | built on OpenFOAM v1912                         |
|   \\\\  /    A nd           |                                                 |
|    \\\\/     M anipulation  |                                                 |
\\*---------------------------------------------------------------------------*/
FoamFile
{
    version     2.0;
    format      ascii;
    class       %s;
    location    "%s";
    object      %s;
}
// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

"""


def write_dict(path, body, cls="dictionary"):
    """An OpenFOAM dictionary file with the usual header"""
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "w") as f:
        f.write(HEADER % (cls, os.path.basename(os.path.dirname(path)),
                          os.path.basename(path)))
        f.write(body)
        f.write("\n// ****************************************************"
                "********************* //\n")


def write_stl(path, name, quads):
    """ASCII STL of quadrilaterals (two triangles each)"""
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "w") as f:
        f.write("solid %s\n" % name)
        for a, b, c, d in quads:
            for tri in ((a, b, c), (a, c, d)):
                f.write("  facet normal 0 0 0\n    outer loop\n")
                for v in tri:
                    f.write("      vertex %.9g %.9g %.9g\n" % tuple(v))
                f.write("    endloop\n  endfacet\n")
        f.write("endsolid %s\n" % name)


def open_box_stl(path, name, hi):
    """Box [0, hi] without its top face (z up)"""
    x1, y1, z1 = hi
    write_stl(path, name, [
        ((0, 0, 0), (0, y1, 0), (x1, y1, 0), (x1, 0, 0)),      # bottom
        ((0, 0, 0), (x1, 0, 0), (x1, 0, z1), (0, 0, z1)),      # y = 0
        ((0, y1, 0), (0, y1, z1), (x1, y1, z1), (x1, y1, 0)),  # y = y1
        ((0, 0, 0), (0, 0, z1), (0, y1, z1), (0, y1, 0)),      # x = 0
        ((x1, 0, 0), (x1, y1, 0), (x1, y1, z1), (x1, 0, z1)),  # x = x1
    ])


def plate_x_stl(path, name, x, y0, y1, z0, z1):
    """Rectangle in the plane x = const"""
    write_stl(path, name, [((x, y0, z0), (x, y1, z0), (x, y1, z1),
                            (x, y0, z1))])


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
    open_box_stl(os.path.join(tri, "tank.stl"), "tank", TANK)
    plate_x_stl(os.path.join(tri, "gate.stl"), "gate", GATE_X, -0.01,
                TANK[1] + 0.01, 0, TANK[2] + 0.01)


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
pressureGradient fluidDensity;  // consistent for eps < 1 (see sphCloud.H)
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
        type            particleFront;
        libs            (dempsphFunctionObjects);
        cloud           fluid;
        direction       (1 0 0);
        origin          (0 0 0);
        quantile        0.995;      // 0.5 % of the particles may be ahead
        writeControl    timeStep;
        writeInterval   20;
    }
    grainsFront
    {
        type            particleFront;
        libs            (dempsphFunctionObjects);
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


def grains_at_rest(src, dst):
    """Copy the grains' restart fields of the time folder src to dst (a
    0/grains folder) with zero velocities and spins: the start of a mixture
    at rest (contact springs restart from zero)"""
    os.makedirs(dst, exist_ok=True)
    loc = os.path.basename(os.path.dirname(os.path.abspath(src + "/")))
    n = None
    for f in sorted(os.listdir(src)):
        with open(os.path.join(src, f)) as fi:
            text = fi.read()
        text = text.replace('"%s/grains"' % loc, '"0/grains"')
        with open(os.path.join(dst, f), "w") as fo:
            fo.write(text)
        if f == "d":
            # the count: "N{d}" (uniform) or "N (...)", after the header
            body = text[text.index("}") + 1:]
            n = int(re.search(r"^\s*(\d+)\s*[{(]?", body, re.M).group(1))
    for f in ("U", "omega"):
        write_dict(os.path.join(dst, f), "%d\n(\n%s)\n" % (n, "(0 0 0)\n"*n),
                   cls="vectorField")
    for f in os.listdir(dst):
        if f not in ("positions", "d", "rho", "species", "id", "U", "omega"):
            os.remove(os.path.join(dst, f))


if __name__ == "__main__":
    import sys
    if len(sys.argv) == 4 and sys.argv[1] == "-grainsAtRest":
        grains_at_rest(sys.argv[2], sys.argv[3])
    else:
        main()
