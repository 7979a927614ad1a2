#!/usr/bin/python3
"""Writes the coupledMomentum case into the folder given as argument.

No walls: a cube of water (12^3 SPH particles, h = 5 mm) falling freely with
60 glass beads (d = 2 mm) inside that start with a slip of 0.2 m/s along x.
Drag, buoyancy and their reaction are the only forces between the clouds,
so the total momentum of fluid + grains must change by (M_f + M_g) g t
only.

    setupCase.py CASE
"""
import os
import sys

sys.path.insert(0, os.path.join(os.environ.get("DEMPSPH_PROJECT_DIR") or
                                os.path.join(os.path.dirname(
                                    os.path.abspath(__file__)), "../../.."),
                                "python"))
from dempsph.dictionary import writeDict  # noqa: E402

H = 0.005
DX = H/1.3
N = 12
L = N*DX
T_END = 0.05
N_GRAINS = 60
D_GRAIN = 0.002
RHO_GRAIN = 2500.0
U_GRAIN = (0.2, 0, 0)
RHO0 = 1000.0


def main(case):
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
writePrecision  17;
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

    writeDict(c("constant", "sphProperties"), """\
kernel          cubicSpline;
dx              %.15g;
hdx             1.3;
rho0            %g;
nu              1e-6;
gamma           1;
maxVelocity     1;
xsph            0.5;
domain          { min (-1 -1 -1); max (1 1 1); }
initialFluid
{
    water
    {
        type        box;
        min         (0 0 0);
        max         (%.15g %.15g %.15g);
    }
}
""" % (DX, RHO0, *(3*[(N + 0.25)*DX])))

    m = 0.5*DX
    writeDict(c("constant", "demProperties"), """\
normalModel         hertz;
dampingModel        tsuji;
tangentialModel     mindlin;
materials
{
    glass { E 1e8; nu 0.2; e 0.9; mu 0.2; rho %g; }
}
domain { min (-1 -1 -1); max (1 1 1); }
injection
{
    beads
    {
        region      { type box; min (%g %g %g); max (%g %g %g); }
        composition { glass 1; }
        dMin        %g;
        dMax        %g;
        U           (%g %g %g);
        chunks      ((0 %.10g));
    }
}
""" % (RHO_GRAIN, m, m, m, L - m, L - m, L - m, D_GRAIN, D_GRAIN, *U_GRAIN,
       (N_GRAINS - 0.5)*RHO_GRAIN*3.141592653589793/6*D_GRAIN**3))

    writeDict(c("constant", "couplingProperties"), """\
dragModel       diFelice;
""")


if __name__ == "__main__":
    main(sys.argv[1])
