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
    Reads the particle files of vtkParticleWriter back with VTK's own
    vtkXMLPolyDataReader (the reader ParaView uses) and checks the point
    count, the vertices, the positions and the values of every array, and
    the ParaView .series file, including its pruning on a restart.

\*---------------------------------------------------------------------------*/

#include <gtest/gtest.h>

#include "vtkParticleWriter.H"
#include "Time.H"
#include "OSspecific.H"
#include "OFstream.H"
#include "IFstream.H"

#include <vtkSmartPointer.h>
#include <vtkXMLPolyDataReader.h>
#include <vtkPolyData.h>
#include <vtkPointData.h>
#include <vtkCellArray.h>
#include <vtkDataArray.h>

#include <fstream>
#include <sstream>

using namespace Foam;

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace
{

//- A case folder with a minimal controlDict in a fresh temporary folder
fileName makeCase()
{
    char tmpl[] = "/tmp/dempsphVtkXXXXXX";
    const fileName root(::mkdtemp(tmpl));
    const fileName dir(root/"case");
    mkDir(dir/"system");
    OFstream os(dir/"system"/"controlDict");
    os  << "FoamFile { version 2.0; format ascii; class dictionary;"
        << " object controlDict; }\n"
        << "application dempsphFoam; startFrom startTime; startTime 0;"
        << " stopAt endTime; endTime 1; deltaT 0.1; writeControl timeStep;"
        << " writeInterval 1; purgeWrite 0; writeFormat ascii;"
        << " writePrecision 8; timeFormat general; timePrecision 6;\n";
    return dir;
}


vtkSmartPointer<vtkPolyData> readBack(const fileName& file)
{
    vtkSmartPointer<vtkXMLPolyDataReader> reader =
        vtkSmartPointer<vtkXMLPolyDataReader>::New();
    reader->SetFileName(file.c_str());
    reader->Update();
    return reader->GetOutput();
}


std::string slurp(const fileName& file)
{
    std::ifstream is(file.c_str());
    std::stringstream ss;
    ss << is.rdbuf();
    return ss.str();
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

TEST(vtkParticleWriter, readBackWithVtkXMLPolyDataReader)
{
    const fileName dir(makeCase());
    Time runTime(Time::controlDictName, dir.path(), dir.name(), "system",
        "constant", false, false);

    const label n = 7;
    pointField x(n);
    vectorField U(n);
    scalarField rho(n);
    labelList id(n);
    for (label i = 0; i < n; ++i)
    {
        x[i] = point(0.1*i, -0.25*i, 1.5 + 0.01*i);
        U[i] = vector(i, 2*i, -3.0*i);
        rho[i] = 1000 + 0.5*i;
        id[i] = 100 + 3*i;
    }

    runTime.setTime(0.25, 3);

    vtkParticleWriter writer(runTime, "fluid");
    writer.open(x);
    writer.write("U", U);
    writer.write("rho", rho);
    writer.write("id", id);
    writer.close();

    const fileName file(dir/"VTK"/"fluid_3.vtp");
    ASSERT_TRUE(isFile(file));

    vtkSmartPointer<vtkPolyData> pd = readBack(file);
    ASSERT_EQ(pd->GetNumberOfPoints(), n);
    EXPECT_EQ(pd->GetNumberOfVerts(), n);

    vtkDataArray* Ua = pd->GetPointData()->GetArray("U");
    vtkDataArray* rhoa = pd->GetPointData()->GetArray("rho");
    vtkDataArray* ida = pd->GetPointData()->GetArray("id");
    ASSERT_NE(Ua, nullptr);
    ASSERT_NE(rhoa, nullptr);
    ASSERT_NE(ida, nullptr);
    EXPECT_EQ(Ua->GetNumberOfComponents(), 3);

    for (label i = 0; i < n; ++i)
    {
        double p[3];
        pd->GetPoint(i, p);
        for (direction d = 0; d < 3; ++d)
        {
            // Positions and fields go out as float: relative 1e-6
            EXPECT_NEAR(p[d], x[i][d], 1e-6*(1 + mag(x[i][d])));
            EXPECT_NEAR(Ua->GetComponent(i, d), U[i][d], 1e-6*(1 + mag(U[i][d])));
        }
        EXPECT_NEAR(rhoa->GetComponent(i, 0), rho[i], 1e-6*rho[i]);
        EXPECT_EQ(label(ida->GetComponent(i, 0)), id[i]);
    }

    // Series file lists the file with its time
    const std::string series(slurp(dir/"VTK"/"fluid.vtp.series"));
    EXPECT_NE(series.find("\"fluid_3.vtp\""), std::string::npos) << series;
    EXPECT_NE(series.find("0.25"), std::string::npos) << series;

    rmDir(dir.path());
}


TEST(vtkParticleWriter, emptyCloudIsAValidFile)
{
    const fileName dir(makeCase());
    Time runTime(Time::controlDictName, dir.path(), dir.name(), "system",
        "constant", false, false);

    vtkParticleWriter writer(runTime, "grains");
    writer.open(pointField());
    writer.write("d", scalarField());
    writer.close();

    vtkSmartPointer<vtkPolyData> pd = readBack(dir/"VTK"/"grains_0.vtp");
    EXPECT_EQ(pd->GetNumberOfPoints(), 0);

    rmDir(dir.path());
}


TEST(vtkParticleWriter, seriesListsEveryWriteAndPrunesOnRestart)
{
    const fileName dir(makeCase());
    pointField x(2, point(1, 2, 3));

    {
        Time runTime(Time::controlDictName, dir.path(), dir.name(), "system",
            "constant", false, false);
        vtkParticleWriter writer(runTime, "fluid");
        for (label k = 1; k <= 3; ++k)
        {
            runTime.setTime(0.1*k, k);
            writer.open(x);
            writer.close();
        }
    }
    std::string series(slurp(dir/"VTK"/"fluid.vtp.series"));
    for (label k = 1; k <= 3; ++k)
    {
        EXPECT_NE(series.find("fluid_" + std::to_string(k) + ".vtp"),
            std::string::npos) << series;
    }

    // A restart from t = 0.1 rewrites t = 0.2: the old 0.2 and 0.3 go
    {
        Time runTime(Time::controlDictName, dir.path(), dir.name(), "system",
            "constant", false, false);
        vtkParticleWriter writer(runTime, "fluid");
        runTime.setTime(0.2, 12);
        writer.open(x);
        writer.close();
    }
    series = slurp(dir/"VTK"/"fluid.vtp.series");
    EXPECT_NE(series.find("fluid_1.vtp"), std::string::npos) << series;
    EXPECT_NE(series.find("fluid_12.vtp"), std::string::npos) << series;
    EXPECT_EQ(series.find("fluid_2.vtp"), std::string::npos) << series;
    EXPECT_EQ(series.find("fluid_3.vtp"), std::string::npos) << series;

    rmDir(dir.path());
}


// ************************************************************************* //
