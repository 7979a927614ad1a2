#!/bin/bash
#------------------------------------------------------------------------------
# Sourced by the demPacking and demRestart case tests: writes, in the current
# folder, a case of about 390 glass beads (d = 2.7 mm, E = 100 MPa, e = 0.9,
# mu = 0.2, rolling resistance 0.005) dropped as one chunk into an open box
# of STL walls (30 x 30 x 40 mm).  Needs lib/caseFunctions ($PY and the
# package python/dempsph).
#------------------------------------------------------------------------------
mkdir -p system constant/triSurface

header()
{
    echo "FoamFile { version 2.0; format ascii; class $1; object $2; }"
}

# Open box 30 x 30 x 40 mm
"$PY" -m dempsph.stl box constant/triSurface/box.stl 0 0 0 0.03 0.03 0.04 box \
    -openTop || exit 1

{ header dictionary controlDict; cat <<'DICT'
application dempsphFoam; startFrom latestTime; startTime 0; stopAt endTime;
endTime 0.4; deltaT 1e-3; adjustTimeStep no; writeControl runTime;
writeInterval 0.005; purgeWrite 0; writeFormat ascii; writePrecision 8;
timeFormat general; timePrecision 6; runTimeModifiable false;
DICT
} > system/controlDict

{ header uniformDimensionedVectorField g
  echo "dimensions [0 1 -2 0 0 0 0]; value (0 0 -9.81);"; } > constant/g

{ header dictionary wallProperties
  echo 'walls { box { file "box.stl"; material steel; } }'; } \
    > constant/wallProperties

{ header dictionary demProperties; cat <<'DICT'
normalModel hertz; dampingModel tsuji; tangentialModel mindlin;
// point contacts need a little rolling/twisting resistance to come to rest
// (a bead spinning about its contact normal never stops otherwise)
rollingModel constantTorque; constantTorqueCoeffs { mu 0.005; }
materials
{
    glass { E 1e8; nu 0.2; e 0.9; mu 0.2; rho 2500; }
    steel { E 2e11; nu 0.3; e 0.9; mu 0.2; }
}
injection
{
    drop
    {
        region { type box; min (0.0016 0.0016 0.0016); max (0.0284 0.0284 0.02); }
        composition { glass 1; }
        dMin 2.7e-3; dMax 2.7e-3;
        chunks ((0 0.01));
        seed 3;
    }
}
writeVTK no;
DICT
} > constant/demProperties

