#!/usr/bin/python3
"""Writes the settlingSphere case into the folder given as argument.

Still water, 37 x 8 x 28 SPH spacings (0.228 x 0.049 x 0.172 m, z up) in an
open tank, SPH h = 8 mm (the paper's drum resolution), spacing h/1.3; the
lattice fits the tank exactly (no particle closer to a wall than the
others).  At t = 0.02 s one sphere per column is injected, 4.5 cm apart
(kernel support radius 1.6 cm: they do not see each other), 2.5 cm from
the side walls.

Still water: the fluid's velocity relaxation (sphProperties damping,
timeScale 0.002 s) stays on for the whole run.  Without it the WCSPH water at
rest of this resolution develops a velocity noise of a few cm/s that grows
with time (measured: mean |u| 0.9, 1.8, 3.3 cm/s at 0.05, 0.1, 0.15 s with
no grains), as large as the PP sphere's terminal velocity; the test is of
the coupling's force balance, so the water is held still.  The reaction on
the fluid is still applied (and damped).

    PET   d = 3 mm, 4 mm    (1350 kg/m3)   sinking from z = 0.14
    glass d = 2.7 mm, 4 mm  (2500 kg/m3)   sinking from z = 0.14
    PP    d = 4 mm          ( 950 kg/m3)   rising from z = 0.035

    setupCase.py CASE [drag]
"""
import os
import sys

sys.path.insert(0, os.path.join(os.environ.get("DEMPSPH_PROJECT_DIR") or
                                os.path.join(os.path.dirname(
                                    os.path.abspath(__file__)), "../../.."),
                                "python"))
from dempsph.dictionary import writeDict  # noqa: E402
from dempsph.stl import box, writeStl  # noqa: E402

H = 0.008
DX = H/1.3
N = (37, 8, 28)
L = tuple(n*DX for n in N)
T_RELEASE = 0.02
T_END = 0.42

SPHERES = [
    # name, species, d, start height
    ("PET3", "PET", 0.003, 0.14),
    ("PET4", "PET", 0.004, 0.14),
    ("glass27", "glass", 0.0027, 0.14),
    ("glass4", "glass", 0.004, 0.14),
    ("PP4", "PP", 0.004, 0.035),
]
RHO = {"PET": 1350.0, "glass": 2500.0, "PP": 950.0}


def x_of(k):
    return 0.5*L[0] + 0.045*(k - 2)


def main(case, drag="diFelice"):
    c = lambda *p: os.path.join(case, *p)

    writeDict(c("system", "controlDict"), """\
application     dempsphFoam;
startFrom       startTime;
startTime       0;
stopAt          endTime;
endTime         %g;
deltaT          1e-4;
writeControl    adjustableRunTime;
writeInterval   0.01;
purgeWrite      0;
writeFormat     ascii;
writePrecision  10;
writeCompression off;
timeFormat      general;
timePrecision   6;
runTimeModifiable false;
adjustTimeStep  yes;
maxDeltaT       1e-3;
functions       {}
""" % T_END)

    writeDict(c("constant", "g"), """\
dimensions      [0 1 -2 0 0 0 0];
value           (0 0 -9.81);
""", cls="uniformDimensionedVectorField")

    writeStl(c("constant", "triSurface", "box.stl"),
             [("box", box((0, 0, 0), (L[0], L[1], 0.25), openTop=True))])
    writeDict(c("constant", "wallProperties"), """\
walls
{
    box
    {
        file        "box.stl";
        material    wall;
    }
}
""")

    # Water up to z = L[2]: the lattice fills the tank's cross-section
    # (region a quarter spacing larger, against round-off in the count)
    writeDict(c("constant", "sphProperties"), """\
kernel          cubicSpline;
dx              %.10g;       // h/1.3
hdx             1.3;            // h = 8 mm
rho0            1000;
nu              1e-6;
gamma           1;
maxVelocity     1;              // c = 10 m/s: hydrostatic rho varies 1.7 %%
xsph            0.5;
wallForce       { D 8.4; }      // 5 g H
damping         { endTime %g; timeScale 0.002; }    // still water
initialFluid
{
    water
    {
        type        box;
        min         (0 0 0);
        max         (%.10g %.10g %.10g);
        hydrostatic true;
    }
}
""" % (DX, T_END + 1, *[(n + 0.25)*DX for n in N]))

    inj = []
    for k, (name, sp, d, z) in enumerate(SPHERES):
        x = x_of(k)
        e = 1e-5
        inj.append("""\
    %s
    {
        region      { type box; min (%g %g %g); max (%g %g %g); }
        composition { %s 1; }
        dMin        %g;
        dMax        %g;
        chunks      ((%g 1e-9));    // one grain
    }""" % (name, x - e, L[1]/2 - e, z - e, x + e, L[1]/2 + e, z + e,
            sp, d, d, T_RELEASE))

    writeDict(c("constant", "demProperties"), """\
normalModel         hertz;
dampingModel        tsuji;
tangentialModel     mindlin;
materials
{
    PET   { E 1e8; nu 0.3; e 0.5; mu 0.3; rho 1350; }
    glass { E 1e8; nu 0.2; e 0.9; mu 0.2; rho 2500; }
    PP    { E 1e8; nu 0.3; e 0.5; mu 0.3; rho 950; }
    wall  { E 1e9; nu 0.3; e 0.5; mu 0.3; rho 7800; }
}
injection
{
%s
}
""" % "\n".join(inj))

    writeDict(c("constant", "couplingProperties"), """\
dragModel       %s;
epsMin          0.3;
""" % drag)


if __name__ == "__main__":
    main(sys.argv[1], *(sys.argv[2:3]))
