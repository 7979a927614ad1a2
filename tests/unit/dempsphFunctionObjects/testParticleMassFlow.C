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
    Unit tests of the particleMassFlow function object on mass ledgers
    without clouds: the column layout (species filter), cumulative masses
    in g, rates over the moving window, the purity column and the window
    continued by a new function object from the samples written with a
    time folder (restart).

\*---------------------------------------------------------------------------*/

#include <gtest/gtest.h>

#include "particleMassFlow.H"
#include "particleMassLedger.H"
#include "Time.H"
#include "OSspecific.H"
#include "OFstream.H"
#include "IFstream.H"
#include "IStringStream.H"

#include <cmath>
#include <map>
#include <string>
#include <sstream>
#include <vector>

using namespace Foam;

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace
{

//- A case with only system/controlDict, removed with the object
struct tmpCase
{
    fileName root;
    fileName dir;

    tmpCase()
    {
        char tmpl[] = "/tmp/dempsphMassFlowXXXXXX";
        root = ::mkdtemp(tmpl);
        dir = root/"case";
        mkDir(dir/"system");
        mkDir(dir/"constant");
        OFstream os(dir/"system"/"controlDict");
        os  << "FoamFile { version 2.0; format ascii; class dictionary;"
            << " object controlDict; }\n"
            << "application dempsphFoam; startFrom startTime; startTime 0;"
            << " stopAt endTime; endTime 10; deltaT 0.1;"
            << " writeControl timeStep; writeInterval 1; purgeWrite 0;"
            << " writeFormat ascii; writePrecision 6; timeFormat general;"
            << " timePrecision 6;\n";
    }

    ~tmpCase()
    {
        rmDir(root);
    }
};


autoPtr<Time> makeTime(const fileName& dir)
{
    return autoPtr<Time>::New
    (
        Time::controlDictName, dir.path(), dir.name(), "system", "constant",
        false, false
    );
}


dictionary dictFrom(const std::string& text)
{
    IStringStream is(text);
    return dictionary(is);
}


//- Columns of a .dat file of a function object, by name
std::map<std::string, std::vector<double>> readDat(const fileName& file)
{
    std::map<std::string, std::vector<double>> cols;
    std::vector<std::string> names;
    IFstream is(file);
    std::string line;
    while (is.getLine(line))
    {
        if (line.empty())
        {
            continue;
        }
        if (line[0] == '#')
        {
            std::istringstream ls(line.substr(1));
            std::string first;
            ls >> first;
            if (first == "Time")
            {
                names.assign(1, "Time");
                std::string name;
                while (ls >> name)
                {
                    names.push_back(name);
                }
            }
            continue;
        }
        std::istringstream ls(line);
        for (const std::string& n : names)
        {
            std::string v;
            ls >> v;
            cols[n].push_back(std::stod(v));
        }
    }
    return cols;
}


const char* const foDict =
    "type particleMassFlow; clouds (grains); species (PET PP);"
    " window 0.3; writePrecision 12;";

} // End anonymous namespace


// * * * * * * * * * * * * * * * * * Tests * * * * * * * * * * * * * * * * * //

TEST(particleMassFlow, balanceRatesAndPurity)
{
    const tmpCase tc;
    autoPtr<Time> runTime(makeTime(tc.dir));

    particleMassLedger books
    (
        runTime(), "grains", wordList({"PET", "PP", "steel"}),
        wordList({"SRZ", "FRZ", "outOfDomain"})
    );

    functionObjects::particleMassFlow fo
    (
        "massFlow", runTime(), dictFrom(foDict)
    );

    // Per 0.1 s: 1 g of each species fed; PET 0.5 g to the SRZ; PP 0.1 g
    // to the SRZ and 0.4 g to the FRZ
    for (label k = 1; k <= 10; ++k)
    {
        runTime().setTime(0.1*k, k);
        books.recordFed(0, 1e-3);
        books.recordFed(1, 1e-3);
        books.recordRemoved(0, 0, 0.5e-3);
        books.recordRemoved(0, 1, 0.1e-3);
        books.recordRemoved(1, 1, 0.4e-3);
        ASSERT_TRUE(fo.write());
    }

    const fileName dat(tc.dir/"postProcessing"/"massFlow"/"0"/"massFlow.dat");
    ASSERT_TRUE(isFile(dat)) << dat;
    auto c = readDat(dat);

    ASSERT_EQ(c["Time"].size(), 10u);
    EXPECT_EQ(c.count("steel_fed"), 0u);       // filtered out
    ASSERT_EQ(c.count("PET_SRZ_rate"), 1u);
    ASSERT_EQ(c.count("purity_PET_SRZ"), 1u);

    // cumulative masses in g
    EXPECT_NEAR(c["PET_fed"].back(), 10, 1e-9);
    EXPECT_NEAR(c["PP_FRZ"].back(), 4, 1e-9);
    EXPECT_NEAR(c["PET_SRZ"][4], 2.5, 1e-9);

    // no cloud: nothing in the drum to sum, the imbalance is undefined
    EXPECT_TRUE(std::isnan(c["PET_inDrum"].back()));
    EXPECT_TRUE(std::isnan(c["PET_imbalance"].back()));

    // rates (g/s) over 0.3 s once a window has passed; before that over
    // the time since the first row
    for (size_t i = 1; i < c["Time"].size(); ++i)
    {
        EXPECT_NEAR(c["PET_fed_rate"][i], 10, 1e-6) << i;
        EXPECT_NEAR(c["PET_SRZ_rate"][i], 5, 1e-6) << i;
        EXPECT_NEAR(c["PP_SRZ_rate"][i], 1, 1e-6) << i;
        EXPECT_NEAR(c["PP_FRZ_rate"][i], 4, 1e-6) << i;
        EXPECT_NEAR(c["PP_outOfDomain_rate"][i], 0, 1e-12) << i;
    }
    EXPECT_EQ(c["PET_fed_rate"][0], 0);

    // purity 0.5/(0.5 + 0.1)
    for (const double p : c["purity_PET_SRZ"])
    {
        EXPECT_NEAR(p, 100*0.5/0.6, 1e-9);
    }

    // the numbers
    const fileName counts
    (
        tc.dir/"postProcessing"/"massFlow"/"0"/"counts.dat"
    );
    auto n = readDat(counts);
    EXPECT_EQ(n["n_PET_fed"].back(), 10);
    EXPECT_EQ(n["n_PP_SRZ"].back(), 10);
    EXPECT_EQ(n["n_PET_inDrum"].back(), -1);     // no cloud
}


TEST(particleMassFlow, windowFollowsChangesAndRestarts)
{
    const tmpCase tc;
    autoPtr<Time> runTime(makeTime(tc.dir));

    particleMassLedger books
    (
        runTime(), "grains", wordList({"PET", "PP"}),
        wordList({"SRZ", "outOfDomain"})
    );

    std::vector<double> rateContinuous;
    {
        functionObjects::particleMassFlow fo
        (
            "massFlow", runTime(), dictFrom(foDict)
        );
        // 0.1 g per 0.1 s to the SRZ up to t = 0.5, then 0.4 g
        for (label k = 1; k <= 6; ++k)
        {
            runTime().setTime(0.1*k, k);
            books.recordRemoved(0, 0, (k <= 5 ? 0.1e-3 : 0.4e-3));
            fo.write();
        }

        // A write time: the window's samples go with the time folder
        runTime().writeNow();
        fo.execute();
        ASSERT_TRUE
        (
            isFile
            (
                tc.dir/"0.6"/"uniform"/"functionObjects"/"massFlow.samples"
            )
        );
    }
    auto c = readDat(tc.dir/"postProcessing"/"massFlow"/"0"/"massFlow.dat");
    ASSERT_EQ(c["PET_SRZ_rate"].size(), 6u);
    EXPECT_NEAR(c["PET_SRZ_rate"][4], 1, 1e-6);
    // window 0.3 s at t = 0.6: (0.4 + 0.1 + 0.1) g/0.3 s
    EXPECT_NEAR(c["PET_SRZ_rate"][5], 2, 1e-6);

    // A new function object started at t = 0.6 (a restart) continues the
    // window: at t = 0.7 (another 0.4 g) the rate is (0.4 + 0.4 + 0.1)/0.3
    {
        functionObjects::particleMassFlow fo
        (
            "massFlow", runTime(), dictFrom(foDict)
        );
        runTime().setTime(0.7, 7);
        books.recordRemoved(0, 0, 0.4e-3);
        fo.write();
    }
    bool found = false;
    for (const fileName& f : readDir(tc.dir/"postProcessing"/"massFlow"/"0"))
    {
        if (f != "massFlow.dat" && f.find("massFlow") == 0)
        {
            auto r = readDat(tc.dir/"postProcessing"/"massFlow"/"0"/f);
            ASSERT_EQ(r["PET_SRZ_rate"].size(), 1u) << f;
            EXPECT_NEAR(r["PET_SRZ_rate"][0], 3, 1e-6);
            found = true;
        }
    }
    EXPECT_TRUE(found) << "second log file not written";
}


TEST(particleMassFlow, badWindowIsReported)
{
    const tmpCase tc;
    autoPtr<Time> runTime(makeTime(tc.dir));

    FatalIOError.throwExceptions();
    FatalError.throwExceptions();
    EXPECT_THROW
    (
        functionObjects::particleMassFlow fo
        (
            "massFlow", runTime(), dictFrom("window 0;")
        ),
        Foam::IOerror
    );
    FatalIOError.dontThrowExceptions();
    FatalError.dontThrowExceptions();
}


// ************************************************************************* //
