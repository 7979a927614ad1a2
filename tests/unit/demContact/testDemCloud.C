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
    Tests of the grain cloud as a whole: injection (mass rate, chunks,
    no overlaps, species mix, reproducibility), removal accounting by
    zone and species, exact restart (startFrom latestTime continues to the
    bit, with contact history), results independent of the number of
    threads, and input errors.

\*---------------------------------------------------------------------------*/

#include <gtest/gtest.h>

#include "demCloud.H"
#include "demTestCase.H"

#ifdef _OPENMP
    #include <omp.h>
#endif

using namespace Foam;
using namespace demTest;

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace
{

const std::string laws
(
    "normalModel hertz; dampingModel tsuji; tangentialModel mindlin;\n"
);

const std::string boxWall
(
    "walls { box { file \"box.stl\"; material steel; } }"
);

//- Two species of different density and a pouring injector
std::string twoSpecies(const std::string& injection)
{
    return laws
      + "materials { PET { E 1e8; nu 0.3; e 0.5; mu 0.3; rho 1350; }"
        " PP { E 1e8; nu 0.3; e 0.5; mu 0.3; rho 950; }"
        " steel { E 2e11; nu 0.3; e 0.5; mu 0.3; } }\n"
      + "injection { " + injection + " }\n";
}

//- Pouring just above the floor: contacts early
const std::string pourLow
(
    "pour { region { type box; min (0.002 0.002 0.001); max (0.018 0.018 0.012); }"
    " composition { PET 0.25; PP 0.75; } dMin 1.5e-3; dMax 2.5e-3;"
    " massRate 0.05; start 0; end 0.02; seed 5; }"
);

const std::string pour
(
    "pour { region { type box; min (0.002 0.002 0.01); max (0.018 0.018 0.03); }"
    " composition { PET 0.25; PP 0.75; } dMin 1.5e-3; dMax 2.5e-3;"
    " massRate 0.01; start 0; end 0.02; seed 5; }"
);


fileName boxCase
(
    const std::string& demProperties,
    const scalar deltaT = 1e-4
)
{
    const fileName dir
    (
        makeCase(demProperties, boxWall, "(0 0 -9.81)", deltaT)
    );
    writeOpenBoxSTL(dir/"constant"/"triSurface"/"box.stl", point::zero,
        point(0.02, 0.02, 0.04));
    return dir;
}


void advance(Time& runTime, wallList& walls, demCloud& grains, label n)
{
    for (label i = 0; i < n; ++i)
    {
        ++runTime;
        walls.move();
        grains.evolve();
    }
}


scalar minGapRatio(const demCloud& grains)
{
    scalar r = VGREAT;
    const pointField& x = grains.positions();
    const scalarField& d = grains.d();
    for (label i = 0; i < x.size(); ++i)
    {
        for (label j = i + 1; j < x.size(); ++j)
        {
            r = min(r, mag(x[i] - x[j])/(0.5*(d[i] + d[j])));
        }
    }
    return r;
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

TEST(injection, massRateNoOverlapSpeciesMixReproducible)
{
    const fileName dir(boxCase(twoSpecies(pour)));
    autoPtr<Time> runTime(makeTime(dir));
    wallList walls(runTime());
    demCloud grains(runTime(), walls);
    EXPECT_EQ(grains.size(), 0);

    // One step: the mass due is injected, without any overlap
    advance(runTime(), walls, grains, 1);
    ASSERT_GT(grains.size(), 0);
    EXPECT_GE(minGapRatio(grains), 0.999);

    advance(runTime(), walls, grains, 99);     // t = 0.01
    scalar mass = 0;
    scalar vol[2] = {0, 0};
    for (label i = 0; i < grains.size(); ++i)
    {
        mass += grains.mass()[i];
        vol[grains.species()[i]] += grains.mass()[i]/grains.rho()[i];
        EXPECT_GE(grains.d()[i], 1.5e-3);
        EXPECT_LE(grains.d()[i], 2.5e-3);
    }
    const scalar mMax = 1350*constant::mathematical::pi/6*pow3(2.5e-3);
    EXPECT_NEAR(mass, 0.01*0.01, mMax);
    // Volume fractions 0.25 / 0.75 to within one grain
    const scalar vMax = constant::mathematical::pi/6*pow3(2.5e-3);
    EXPECT_NEAR(vol[0]/(vol[0] + vol[1]), 0.25, vMax/(vol[0] + vol[1]));

    // The same seed gives the same grains
    const fileName dir2(boxCase(twoSpecies(pour)));
    autoPtr<Time> runTime2(makeTime(dir2));
    wallList walls2(runTime2());
    demCloud grains2(runTime2(), walls2);
    advance(runTime2(), walls2, grains2, 100);
    ASSERT_EQ(grains2.size(), grains.size());
    for (label i = 0; i < grains.size(); ++i)
    {
        EXPECT_EQ(grains2.ids()[i], grains.ids()[i]);
        EXPECT_EQ(grains2.positions()[i], grains.positions()[i]);
    }
}


TEST(injection, chunksAtGivenTimes)
{
    const std::string chunk
    (
        "batch { region { type box; min (0.002 0.002 0.002);"
        " max (0.018 0.018 0.03); } composition { PP 1; }"
        " dMin 2e-3; dMax 2e-3; chunks ((0 0.001) (0.005 0.0005)); }"
    );
    const fileName dir(boxCase(twoSpecies(chunk)));
    autoPtr<Time> runTime(makeTime(dir));
    wallList walls(runTime());
    demCloud grains(runTime(), walls);
    const scalar m1 = 950*constant::mathematical::pi/6*pow3(2e-3);

    advance(runTime(), walls, grains, 1);
    const label n1 = grains.size();
    EXPECT_EQ(n1, label(std::ceil(0.001/m1)));
    advance(runTime(), walls, grains, 40);
    EXPECT_EQ(grains.size(), n1);
    advance(runTime(), walls, grains, 10);      // past t = 0.005
    EXPECT_EQ(grains.size(), label(std::ceil(0.0015/m1)));
    EXPECT_GE(minGapRatio(grains), 0.98);       // overlaps only by settling
}


TEST(removal, countedByZoneAndSpecies)
{
    // Grains fall out of an open-bottom region into a removal zone
    const fileName dir
    (
        makeCase
        (
            twoSpecies(pour)
          + "domain { min (-1 -1 -0.5); max (1 1 1); }\n"
            "removalZones { sink { type box; min (-1 -1 -1); max (1 1 -0.01); } }\n",
            "",
            "(0 0 -9.81)",
            1e-4
        )
    );
    autoPtr<Time> runTime(makeTime(dir));
    wallList walls(runTime());
    demCloud grains(runTime(), walls);
    ASSERT_EQ(grains.removalZoneNames().size(), 2);
    EXPECT_EQ(grains.removalZoneIndex("sink"), 0);
    EXPECT_EQ(grains.removalZoneIndex("outOfDomain"), 1);

    advance(runTime(), walls, grains, 1300);    // t = 0.13: all fell
    EXPECT_EQ(grains.size(), 0);
    const label PET = grains.speciesIndex("PET");
    const label PP = grains.speciesIndex("PP");
    const scalar mSink =
        grains.removedMass()[0][PET] + grains.removedMass()[0][PP];
    const scalar mMax = 1350*constant::mathematical::pi/6*pow3(2.5e-3);
    EXPECT_NEAR(mSink, 0.01*0.02, mMax);
    EXPECT_EQ(grains.removedNumber()[1][PET] + grains.removedNumber()[1][PP], 0);
    EXPECT_GT(grains.removedNumber()[0][PET], 0);

    // The books balance: fed = removed (none left, none initially)
    const particleMassLedger& books = grains.ledger();
    EXPECT_TRUE
    (
        runTime().foundObject<particleMassLedger>("grains:massLedger")
    );
    for (const label s : {PET, PP})
    {
        EXPECT_EQ(books.initial(s).count(), 0);
        EXPECT_EQ(books.fed(s).count(), books.removedCount(s));
        EXPECT_NEAR(books.fed(s).mass(), books.removedMass(s), 1e-15);
    }
}


TEST(restart, continuesExactlyWithContactHistory)
{
    const std::string props(twoSpecies(pourLow));
    const label nFirst = 200, nSecond = 60;

    // Reference: straight through
    pointField xRef;
    vectorField URef, wRef;
    labelList idRef;
    {
        const fileName dir(boxCase(props));
        autoPtr<Time> runTime(makeTime(dir));
        wallList walls(runTime());
        demCloud grains(runTime(), walls);
        advance(runTime(), walls, grains, nFirst + nSecond);
        xRef = grains.positions();
        URef = grains.U();
        wRef = grains.omega();
        idRef = grains.ids();
    }

    // Stop, write, restart from the written time
    const fileName dir(boxCase(props));
    scalar tWrite;
    {
        autoPtr<Time> runTime(makeTime(dir));
        wallList walls(runTime());
        demCloud grains(runTime(), walls);
        advance(runTime(), walls, grains, nFirst);
        ASSERT_GT(grains.nPairContacts(), 0);   // springs are loaded
        tWrite = runTime().value();
        grains.write();
    }
    ASSERT_TRUE(isFile(dir/Time::timeName(tWrite)/"grains"/"positions"));
    ASSERT_TRUE(isFile(dir/Time::timeName(tWrite)/"grains"/"contactXi"));
    {
        autoPtr<Time> runTime(makeTime(dir));
        runTime().setTime(tWrite, nFirst);
        wallList walls(runTime());
        demCloud grains(runTime(), walls);
        advance(runTime(), walls, grains, nSecond);

        ASSERT_EQ(grains.size(), xRef.size());
        label nDiff = 0;
        for (label i = 0; i < grains.size(); ++i)
        {
            // Storage order may differ: match by id
            const label k = idRef.find(grains.ids()[i]);
            ASSERT_GE(k, 0);
            for (direction c = 0; c < 3; ++c)
            {
                nDiff += (grains.positions()[i][c] != xRef[k][c]);
                nDiff += (grains.U()[i][c] != URef[k][c]);
                nDiff += (grains.omega()[i][c] != wRef[k][c]);
            }
        }
        EXPECT_EQ(nDiff, 0) << "values differing after the restart";
    }
}


#ifdef _OPENMP
TEST(threads, resultsIndependentOfThreadCount)
{
    const std::string props(twoSpecies(pourLow));
    const label savedMin = demCloud::minParallelSize;
    demCloud::minParallelSize = 0;
    List<pointField> x(2);
    List<labelList> ids(2);
    const int nThreads[2] = {1, 2};
    const int saved = omp_get_max_threads();
    for (label run = 0; run < 2; ++run)
    {
        omp_set_num_threads(nThreads[run]);
        const fileName dir(boxCase(props));
        autoPtr<Time> runTime(makeTime(dir));
        wallList walls(runTime());
        demCloud grains(runTime(), walls);
        advance(runTime(), walls, grains, 200);
        EXPECT_GT(grains.nPairContacts(), 0);
        x[run] = grains.positions();
        ids[run] = grains.ids();
    }
    omp_set_num_threads(saved);
    demCloud::minParallelSize = savedMin;
    ASSERT_EQ(x[0].size(), x[1].size());
    for (label i = 0; i < x[0].size(); ++i)
    {
        EXPECT_EQ(ids[0][i], ids[1][i]);
        EXPECT_EQ(x[0][i], x[1][i]);
    }
}
#endif


TEST(input, errorsNameTheEntry)
{
    FatalIOError.throwExceptions();
    FatalError.throwExceptions();

    // Unknown normal model: the valid ones are listed
    {
        const fileName dir
        (
            boxCase
            (
                "normalModel hurtz; dampingModel tsuji; tangentialModel mindlin;\n"
              + materials()
            )
        );
        autoPtr<Time> runTime(makeTime(dir));
        wallList walls(runTime());
        try
        {
            demCloud grains(runTime(), walls);
            FAIL() << "no error for an unknown normal model";
        }
        catch (const Foam::IOerror& err)
        {
            const std::string msg(err.message());
            EXPECT_NE(msg.find("hertz"), std::string::npos) << msg;
            EXPECT_NE(msg.find("hooke"), std::string::npos) << msg;
            EXPECT_NE(std::string(err.ioFileName()).find("demProperties"),
                std::string::npos);
        }
    }

    // Wall material not among the materials
    {
        const fileName dir
        (
            boxCase
            (
                laws
              + "materials { glass { E 1e8; nu 0.2; e 0.9; mu 0.2; rho 2500; } }"
            )
        );
        autoPtr<Time> runTime(makeTime(dir));
        wallList walls(runTime());
        try
        {
            demCloud grains(runTime(), walls);
            FAIL() << "no error for an unknown wall material";
        }
        catch (const Foam::IOerror& err)
        {
            EXPECT_NE(std::string(err.message()).find("steel"),
                std::string::npos);
        }
    }

    // Unknown species in an injector
    {
        const fileName dir
        (
            boxCase
            (
                twoSpecies
                (
                    "p { region { type box; min (0 0 0); max (1 1 1); }"
                    " composition { HDPE 1; } dMin 1e-3; dMax 1e-3;"
                    " massRate 1; }"
                )
            )
        );
        autoPtr<Time> runTime(makeTime(dir));
        wallList walls(runTime());
        EXPECT_THROW(demCloud grains(runTime(), walls), Foam::IOerror);
    }

    FatalIOError.dontThrowExceptions();
    FatalError.dontThrowExceptions();
}


// ************************************************************************* //
