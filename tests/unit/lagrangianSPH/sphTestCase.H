/*---------------------------------------------------------------------------*\
  =========                 |
  \\      /  F ield         | dempsphFoam: DEM-SPH particle solver
   \\    /   O peration     | built on OpenFOAM
    \\  /    A nd           |
     \\/     M anipulation  |
-------------------------------------------------------------------------------
    Copyright (C) 2026 dempsphFoam developers
-------------------------------------------------------------------------------
License
    This file is part of dempsphFoam.

    dempsphFoam is free software: you can redistribute it and/or modify it
    under the terms of the GNU General Public License as published by
    the Free Software Foundation, either version 3 of the License, or
    (at your option) any later version.

    dempsphFoam is distributed in the hope that it will be useful, but WITHOUT
    ANY WARRANTY; without even the implied warranty of MERCHANTABILITY or
    FITNESS FOR A PARTICULAR PURPOSE.  See the GNU General Public License
    for more details.

    You should have received a copy of the GNU General Public License
    along with dempsphFoam.  If not, see <http://www.gnu.org/licenses/>.


Description
    Helpers of the lagrangianSPH unit tests: a throw-away case folder with
    system/controlDict, constant/sphProperties, constant/g and optional
    STL walls, and small utilities on clouds.

\*---------------------------------------------------------------------------*/

#ifndef sphTestCase_H
#define sphTestCase_H

#include "Time.H"
#include "OSspecific.H"
#include "OFstream.H"
#include "sphCloud.H"
#include "wallList.H"
#include "Map.H"
#include <string>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace sphTest
{

using namespace Foam;

//- Header of an OpenFOAM dictionary file
inline std::string header(const std::string& cls, const std::string& object)
{
    return
        "FoamFile { version 2.0; format ascii; class " + cls
      + "; object " + object + "; }\n";
}


//- Write an ASCII STL of an axis-aligned box (closed, or without its top
//  face z = max when open)
inline void writeBoxStl
(
    const fileName& file,
    const point& lo,
    const point& hi,
    const bool openTop
)
{
    OFstream os(file);
    os.precision(12);
    const point c[8] =
    {
        point(lo.x(), lo.y(), lo.z()), point(hi.x(), lo.y(), lo.z()),
        point(hi.x(), hi.y(), lo.z()), point(lo.x(), hi.y(), lo.z()),
        point(lo.x(), lo.y(), hi.z()), point(hi.x(), lo.y(), hi.z()),
        point(hi.x(), hi.y(), hi.z()), point(lo.x(), hi.y(), hi.z())
    };
    // Quads (outward normals), z-max last
    const int q[6][4] =
    {
        {0, 3, 2, 1}, {0, 1, 5, 4}, {1, 2, 6, 5},
        {2, 3, 7, 6}, {3, 0, 4, 7}, {4, 5, 6, 7}
    };
    os  << "solid box\n";
    for (int f = 0; f < (openTop ? 5 : 6); ++f)
    {
        const int tri[2][3] = {{q[f][0], q[f][1], q[f][2]},
                               {q[f][0], q[f][2], q[f][3]}};
        for (int t = 0; t < 2; ++t)
        {
            os  << "facet normal 0 0 0\nouter loop\n";
            for (int v = 0; v < 3; ++v)
            {
                const point& p = c[tri[t][v]];
                os  << "vertex " << p.x() << ' ' << p.y() << ' ' << p.z()
                    << '\n';
            }
            os  << "endloop\nendfacet\n";
        }
    }
    os  << "endsolid box\n";
}


//- A case folder under a fresh temporary folder
//  controlDict: fixed deltaT, writes every writeInterval steps
inline fileName makeCase
(
    const std::string& sphProperties,
    const vector& g = vector::zero,
    const scalar deltaT = 1e-4,
    const label writeInterval = 1000000,
    const std::string& startFrom = "startTime"
)
{
    char tmpl[] = "/tmp/dempsphSphXXXXXX";
    const fileName root(::mkdtemp(tmpl));
    const fileName dir(root/"case");
    mkDir(dir/"system");
    mkDir(dir/"constant"/"triSurface");
    {
        OFstream os(dir/"system"/"controlDict");
        os.precision(17);
        os  << header("dictionary", "controlDict").c_str()
            << "application dempsphFoam; startFrom " << startFrom.c_str()
            << "; startTime 0; stopAt endTime; endTime 1000; deltaT "
            << deltaT << "; writeControl timeStep; writeInterval "
            << writeInterval << "; purgeWrite 0; writeFormat ascii;"
            << " writePrecision 8; timeFormat general; timePrecision 10;"
            << " runTimeModifiable no;\n";
    }
    {
        OFstream os(dir/"constant"/"sphProperties");
        os  << header("dictionary", "sphProperties").c_str() << sphProperties.c_str()
            << '\n';
    }
    {
        OFstream os(dir/"constant"/"g");
        os  << header("uniformDimensionedVectorField", "g").c_str()
            << "dimensions [0 1 -2 0 0 0 0]; value (" << g.x() << ' '
            << g.y() << ' ' << g.z() << ");\n";
    }
    return dir;
}


//- Time of a test case (no function objects, no libraries)
inline autoPtr<Time> makeTime(const fileName& dir)
{
    return autoPtr<Time>
    (
        new Time
        (
            Time::controlDictName,
            dir.path(),
            dir.name(),
            "system",
            "constant",
            false,
            false
        )
    );
}


//- Walls from a dictionary string ("" = none)
inline autoPtr<wallList> makeWalls(const Time& runTime, const std::string& s)
{
    IStringStream is(s);
    const dictionary dict(is);
    return autoPtr<wallList>(new wallList(runTime, dict));
}


//- One time step as the solver takes it
inline void step(Time& runTime, wallList& walls, sphCloud& fluid)
{
    ++runTime;
    walls.move();
    fluid.evolve();
    runTime.write();
}


//- Map of particle id to storage index
inline Map<label> idMap(const sphCloud& fluid)
{
    Map<label> m(2*fluid.size());
    forAll(fluid.ids(), i)
    {
        m.insert(fluid.ids()[i], i);
    }
    return m;
}


//- A small fluid dictionary: a box of fluid on a lattice
inline std::string fluidDict
(
    const std::string& kernel = "cubicSpline",
    const std::string& extra = "",
    const std::string& box = "min (0 0 0); max (0.1 0.08 0.12);",
    const scalar dx = 0.01
)
{
    return
        "kernel " + kernel + "; dx " + std::to_string(dx)
      + "; hdx 1.3; rho0 1000; nu 1e-6; maxVelocity 1.5;\n"
      + extra
      + "\ninitialFluid { column { type box; " + box + " } }\n";
}

} // End namespace sphTest

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
