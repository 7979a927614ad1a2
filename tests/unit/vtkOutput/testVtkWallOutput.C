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
    Moving STL walls are written for ParaView as PolyData surfaces with
    their own .series: read back with vtkXMLPolyDataReader, the surface of
    a rotating box has its triangles, and its points are where the
    rotatingMotion puts them.

\*---------------------------------------------------------------------------*/

#include <gtest/gtest.h>

#include "wallList.H"
#include "Time.H"
#include "OSspecific.H"
#include "OFstream.H"
#include "mathematicalConstants.H"

#include <vtkSmartPointer.h>
#include <vtkXMLPolyDataReader.h>
#include <vtkPolyData.h>
#include <vtkPointData.h>
#include <vtkDataArray.h>

#include <fstream>
#include <sstream>

using namespace Foam;

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace
{

// Unit cube [0,1]^3 as 12 triangles
void writeCube(const fileName& file)
{
    const point v[8] =
    {
        point(0, 0, 0), point(1, 0, 0), point(1, 1, 0), point(0, 1, 0),
        point(0, 0, 1), point(1, 0, 1), point(1, 1, 1), point(0, 1, 1)
    };
    const int q[6][4] =
    {
        {0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4},
        {3, 7, 6, 2}, {0, 4, 7, 3}, {1, 2, 6, 5}
    };
    OFstream os(file);
    os  << "solid cube\n";
    for (const auto& f : q)
    {
        const int tri[2][3] = {{f[0], f[1], f[2]}, {f[0], f[2], f[3]}};
        for (const auto& t : tri)
        {
            os  << "facet normal 0 0 0\nouter loop\n";
            for (const int k : t)
            {
                os  << "vertex " << v[k].x() << ' ' << v[k].y() << ' '
                    << v[k].z() << nl;
            }
            os  << "endloop\nendfacet\n";
        }
    }
    os  << "endsolid cube\n";
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

TEST(vtkWallOutput, rotatingWallReadBackWithVtkXMLPolyDataReader)
{
    char tmpl[] = "/tmp/dempsphVtkWallXXXXXX";
    const fileName root(::mkdtemp(tmpl));
    const fileName dir(root/"case");
    mkDir(dir/"system");
    mkDir(dir/"constant"/"triSurface");
    {
        OFstream os(dir/"system"/"controlDict");
        os  << "FoamFile { version 2.0; format ascii; class dictionary;"
            << " object controlDict; }\n"
            << "application dempsphFoam; startFrom startTime; startTime 0;"
            << " stopAt endTime; endTime 1; deltaT 0.25;"
            << " writeControl timeStep; writeInterval 1;\n";
    }
    writeCube(dir/"constant"/"triSurface"/"cube.stl");

    Time runTime(Time::controlDictName, root, "case", "system", "constant",
        false, false);

    // Quarter turn per second about the z axis through the origin
    const scalar omega = 0.5*constant::mathematical::pi;
    dictionary wallsDict;
    {
        dictionary cube;
        cube.add("file", fileName("cube.stl"));
        cube.add("solidBodyMotionFunction", word("rotatingMotion"));
        cube.add("origin", point::zero);
        cube.add("axis", vector(0, 0, 1));
        cube.add("omega", omega);
        wallsDict.add("cube", cube);
    }
    wallList walls(runTime, wallsDict);

    // One second: a quarter turn
    for (label i = 0; i < 4; ++i)
    {
        runTime.setDeltaT(0.25);
        ++runTime;
        walls.move();
    }
    walls.writeVTK();

    const fileName file(dir/"VTK"/("cube_" + Foam::name(runTime.timeIndex()) + ".vtp"));
    ASSERT_TRUE(isFile(file)) << file;

    vtkSmartPointer<vtkXMLPolyDataReader> reader =
        vtkSmartPointer<vtkXMLPolyDataReader>::New();
    reader->SetFileName(file.c_str());
    reader->Update();
    vtkPolyData* pd = reader->GetOutput();

    EXPECT_EQ(pd->GetNumberOfPolys(), 12);
    ASSERT_EQ(pd->GetNumberOfPoints(), 8);

    // After a quarter turn about z, (x, y) -> (-y, x): the cube occupies
    // [-1, 0] x [0, 1] x [0, 1]
    double bounds[6];
    pd->GetBounds(bounds);
    EXPECT_NEAR(bounds[0], -1, 1e-5);
    EXPECT_NEAR(bounds[1], 0, 1e-5);
    EXPECT_NEAR(bounds[2], 0, 1e-5);
    EXPECT_NEAR(bounds[3], 1, 1e-5);
    EXPECT_NEAR(bounds[4], 0, 1e-5);
    EXPECT_NEAR(bounds[5], 1, 1e-5);

    // Wall velocity omega x r at each point
    vtkDataArray* U = pd->GetPointData()->GetArray("U");
    ASSERT_NE(U, nullptr);
    for (vtkIdType i = 0; i < pd->GetNumberOfPoints(); ++i)
    {
        double p[3];
        pd->GetPoint(i, p);
        const vector expected(vector(0, 0, omega) ^ vector(p[0], p[1], p[2]));
        for (direction d = 0; d < 3; ++d)
        {
            EXPECT_NEAR(U->GetComponent(i, d), expected[d], 1e-4);
        }
    }

    // Its own series
    std::ifstream is((dir/"VTK"/"cube.vtp.series").c_str());
    std::stringstream ss;
    ss << is.rdbuf();
    EXPECT_NE(ss.str().find(file.name()), std::string::npos) << ss.str();

    rmDir(root);
}


// ************************************************************************* //
