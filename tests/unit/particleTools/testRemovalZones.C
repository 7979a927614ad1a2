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
    Unit tests of the remove zones and the mass ledger of a cloud
    (particleRemovalZones, particleMassLedger): zone membership and order,
    the parallel flag pass, input errors, compensated book keeping, the
    balance, and the restart round trip of <time>/<cloud>/massLedger
    (exact, zones matched by name); the chunk schedule of the lattice
    feed of fluid particles (rate, restart continuity, top-first filling).

\*---------------------------------------------------------------------------*/

#include <gtest/gtest.h>

#include "particleRemovalZones.H"
#include "particleMassLedger.H"
#include "latticeFeed.H"
#include "runProgress.H"
#include "Time.H"
#include "IOdictionary.H"
#include "OSspecific.H"
#include "OFstream.H"
#include "IFstream.H"
#include "IStringStream.H"
#include "OStringStream.H"
#include "Random.H"
#include "mathematicalConstants.H"

#include <string>
#include <algorithm>

using namespace Foam;

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace
{

//- A case folder with only system/controlDict in a fresh temporary
//  folder, removed with the object
struct tmpCase
{
    fileName root;
    fileName dir;

    explicit tmpCase(const std::string& controls = "")
    {
        char tmpl[] = "/tmp/dempsphZonesXXXXXX";
        root = ::mkdtemp(tmpl);
        dir = root/"case";
        mkDir(dir/"system");
        mkDir(dir/"constant");
        OFstream os(dir/"system"/"controlDict");
        os  << "FoamFile { version 2.0; format ascii; class dictionary;"
            << " object controlDict; }\n"
            << "application dempsphFoam; startFrom latestTime; startTime 0;"
            << " stopAt endTime; endTime 10; deltaT 0.1;"
            << " writeControl timeStep; writeInterval 1; purgeWrite 0;"
            << " writeFormat ascii; writePrecision 6; timeFormat general;"
            << " timePrecision 6; " << controls.c_str() << "\n";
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


const char* const drumZones =
    "removeZones"
    "{"
    "    SRZ { type box; min (0 0.06 -0.04); max (0.4 0.085 0.12); }"
    "    FRZ { type box; min (-0.2 -0.24 -0.24); max (-0.005 0.24 0.24); }"
    "    pipe { type cylinder; point1 (1 0 0); point2 (2 0 0); radius 0.1; }"
    "}";

} // End anonymous namespace


// * * * * * * * * * * * * * * * * * Zones * * * * * * * * * * * * * * * * * //

TEST(removalZones, membershipAndSlots)
{
    const tmpCase tc;
    const fileName& dir = tc.dir;
    autoPtr<Time> runTime(makeTime(dir));

    const particleRemovalZones zones(dictFrom(drumZones), runTime());

    ASSERT_EQ(zones.size(), 3);
    EXPECT_EQ(zones.names(), wordList({"SRZ", "FRZ", "pipe"}));
    EXPECT_EQ(zones.slotNames(), wordList({"SRZ", "FRZ", "pipe", "outOfDomain"}));
    EXPECT_EQ(zones.outOfDomain(), 3);

    EXPECT_EQ(zones.zoneOf(point(0.2, 0.07, 0.0)), 0);
    EXPECT_EQ(zones.zoneOf(point(-0.1, 0.0, 0.0)), 1);
    EXPECT_EQ(zones.zoneOf(point(1.5, 0.05, 0.05)), 2);
    EXPECT_EQ(zones.zoneOf(point(1.5, 0.09, 0.09)), -1);  // box, not cylinder
    EXPECT_EQ(zones.zoneOf(point(0.2, 0.0, 0.0)), -1);    // in the drum
    EXPECT_EQ(zones.zoneOf(point(0.2, 0.07, 0.13)), -1);  // beside the SRZ
    EXPECT_EQ(zones.zoneOf(point(-0.001, 0.0, 0.0)), -1); // not yet out
}


TEST(removalZones, firstZoneWinsOnOverlap)
{
    const tmpCase tc;
    const fileName& dir = tc.dir;
    autoPtr<Time> runTime(makeTime(dir));

    const particleRemovalZones zones
    (
        dictFrom
        (
            "removeZones { big { type box; min (0 0 0); max (1 1 1); }"
            " small { type box; min (0.4 0.4 0.4); max (0.6 0.6 0.6); } }"
        ),
        runTime()
    );
    EXPECT_EQ(zones.zoneOf(point(0.5, 0.5, 0.5)), 0);

    const particleRemovalZones swapped
    (
        dictFrom
        (
            "removeZones {"
            " small { type box; min (0.4 0.4 0.4); max (0.6 0.6 0.6); }"
            " big { type box; min (0 0 0); max (1 1 1); } }"
        ),
        runTime()
    );
    EXPECT_EQ(swapped.zoneOf(point(0.5, 0.5, 0.5)), 0);
    EXPECT_EQ(swapped.zoneOf(point(0.1, 0.1, 0.1)), 1);
}


TEST(removalZones, flagMatchesZoneOf)
{
    const tmpCase tc;
    const fileName& dir = tc.dir;
    autoPtr<Time> runTime(makeTime(dir));
    const particleRemovalZones zones(dictFrom(drumZones), runTime());

    Random rnd(1234);
    pointField pts(20000);
    for (point& p : pts)
    {
        p = point
        (
            rnd.position<scalar>(-0.3, 2.2),
            rnd.position<scalar>(-0.3, 0.3),
            rnd.position<scalar>(-0.3, 0.3)
        );
    }

    labelList zone;
    const label n = zones.flag(pts, zone);

    ASSERT_EQ(zone.size(), pts.size());
    label nExpected = 0;
    forAll(pts, i)
    {
        const label z = zones.zoneOf(pts[i]);
        EXPECT_EQ(zone[i], z);
        nExpected += (z >= 0);
    }
    EXPECT_EQ(n, nExpected);
    EXPECT_GT(n, 0);
    EXPECT_LT(n, pts.size());
}


TEST(removalZones, noZones)
{
    const tmpCase tc;
    const fileName& dir = tc.dir;
    autoPtr<Time> runTime(makeTime(dir));

    const particleRemovalZones zones(dictFrom("rho0 1000;"), runTime());
    EXPECT_TRUE(zones.empty());
    EXPECT_EQ(zones.slotNames(), wordList({"outOfDomain"}));
    EXPECT_EQ(zones.zoneOf(point::zero), -1);

    labelList zone;
    EXPECT_EQ(zones.flag(pointField(5, point::zero), zone), 0);
    EXPECT_EQ(zone, labelList(5, -1));

    const particleRemovalZones none;
    EXPECT_EQ(none.outOfDomain(), 0);

    // The alternative spelling
    const particleRemovalZones alias
    (
        dictFrom
        (
            "removalZones { sink { type box; min (0 0 0); max (1 1 1); } }"
        ),
        runTime()
    );
    EXPECT_EQ(alias.slotNames(), wordList({"sink", "outOfDomain"}));
}


TEST(removalZones, badInputIsReported)
{
    const tmpCase tc;
    const fileName& dir = tc.dir;
    autoPtr<Time> runTime(makeTime(dir));

    FatalIOError.throwExceptions();
    FatalError.throwExceptions();

    // A zone that is not a dictionary
    try
    {
        particleRemovalZones z(dictFrom("removeZones { SRZ 1; }"), runTime());
        FAIL() << "no error for a zone that is not a dictionary";
    }
    catch (const Foam::IOerror& err)
    {
        EXPECT_NE(std::string(err.message()).find("SRZ"), std::string::npos);
    }

    // The reserved slot name
    EXPECT_THROW
    (
        particleRemovalZones z
        (
            dictFrom
            (
                "removeZones { outOfDomain"
                " { type box; min (0 0 0); max (1 1 1); } }"
            ),
            runTime()
        ),
        Foam::IOerror
    );

    // removeZones not a dictionary
    EXPECT_THROW
    (
        particleRemovalZones z(dictFrom("removeZones 1;"), runTime()),
        Foam::IOerror
    );

    // An unknown region type names the valid ones
    try
    {
        particleRemovalZones z
        (
            dictFrom("removeZones { SRZ { type sphere; } }"),
            runTime()
        );
        FAIL() << "no error for an unknown zone type";
    }
    catch (const Foam::IOerror& err)
    {
        const std::string msg(err.message());
        EXPECT_NE(msg.find("sphere"), std::string::npos) << msg;
        EXPECT_NE(msg.find("box"), std::string::npos) << msg;
    }

    // A box with max < min
    EXPECT_THROW
    (
        particleRemovalZones z
        (
            dictFrom("removeZones { SRZ { type box; min (1 0 0); max (0 1 1); } }"),
            runTime()
        ),
        Foam::IOerror
    );

    FatalIOError.dontThrowExceptions();
    FatalError.dontThrowExceptions();
}


// * * * * * * * * * * * * * * * * * Ledger  * * * * * * * * * * * * * * * * //

TEST(massLedger, booksAndBalance)
{
    const tmpCase tc;
    const fileName& dir = tc.dir;
    autoPtr<Time> runTime(makeTime(dir));

    particleMassLedger ledger
    (
        runTime(), "grains", wordList({"PET", "PP"}),
        wordList({"SRZ", "FRZ", "outOfDomain"})
    );
    EXPECT_FALSE(ledger.restarted());
    EXPECT_EQ(ledger.findSpecies("PP"), 1);
    EXPECT_EQ(ledger.findSpecies("water"), -1);
    EXPECT_EQ(ledger.findSlot("FRZ"), 1);

    ledger.recordInitial(0, 0.5);
    ledger.recordFed(0, 1.0);
    ledger.recordFed(0, 2.0);
    ledger.recordFed(1, 3.0);
    ledger.recordRemoved(0, 0, 1.5);
    ledger.recordRemoved(1, 1, 1.0);
    ledger.recordRemoved(2, 1, 0.25);

    EXPECT_EQ(ledger.initial(0).count(), 1);
    EXPECT_DOUBLE_EQ(ledger.fed(0).mass(), 3.0);
    EXPECT_EQ(ledger.fed(0).count(), 2);
    EXPECT_DOUBLE_EQ(ledger.suppliedMass(0), 3.5);
    EXPECT_EQ(ledger.suppliedCount(0), 3);
    EXPECT_DOUBLE_EQ(ledger.removedMass(1), 1.25);
    EXPECT_EQ(ledger.removedCount(1), 2);
    EXPECT_DOUBLE_EQ(ledger.expectedMass(0), 2.0);
    EXPECT_EQ(ledger.expectedCount(0), 2);
    EXPECT_DOUBLE_EQ(ledger.expectedMass(1), 1.75);
    EXPECT_EQ(ledger.expectedCount(1), -1);   // books, not a check
    EXPECT_EQ(ledger.removed(0, 1).count(), 0);

    ledger.clear();
    EXPECT_EQ(ledger.suppliedCount(0), 0);
    EXPECT_EQ(ledger.removedMass(1), 0);
}


TEST(massLedger, compensatedSums)
{
    const tmpCase tc;
    const fileName& dir = tc.dir;
    autoPtr<Time> runTime(makeTime(dir));

    particleMassLedger ledger
    (
        runTime(), "fluid", wordList({"water"}), wordList({"outOfDomain"})
    );

    // A million SPH particles of 0.1 g: a naive double sum drifts by
    // about 1e-10 relative, the books must stay within one rounding
    const scalar m = 1e-4;
    const label n = 1000000;
    scalar naive = 0;
    for (label i = 0; i < n; ++i)
    {
        ledger.recordFed(0, m);
        naive += m;
    }
    const long double exact = static_cast<long double>(m)*n;
    const scalar errBooks =
        mag(scalar(static_cast<long double>(ledger.fed(0).mass()) - exact));
    const scalar errNaive =
        mag(scalar(static_cast<long double>(naive) - exact));

    EXPECT_LE(errBooks, 2*2.3e-16*100.0) << errBooks;
    EXPECT_GT(errNaive, 10*errBooks);
    EXPECT_EQ(ledger.fed(0).count(), n);

    // Large plus many small: the small ones are not lost
    particleMassLedger::account a;
    a.add(1e8);
    for (label i = 0; i < 1000; ++i)
    {
        a.add(1e-9);
    }
    EXPECT_EQ(a.mass(), 1e8 + 1e-6);
    EXPECT_GT(a.mass(), 1e8);
}


TEST(massLedger, registeredPerCloud)
{
    const tmpCase tc;
    const fileName& dir = tc.dir;
    autoPtr<Time> runTime(makeTime(dir));

    particleMassLedger fluid
    (
        runTime(), "fluid", wordList({"water"}),
        wordList({"SRZ", "FRZ", "outOfDomain"})
    );
    particleMassLedger grains
    (
        runTime(), "grains", wordList({"PET", "PP"}),
        wordList({"SRZ", "FRZ", "outOfDomain"})
    );

    EXPECT_EQ(particleMassLedger::registryName("fluid"), "fluid:massLedger");
    ASSERT_TRUE
    (
        runTime().foundObject<particleMassLedger>("fluid:massLedger")
    );
    ASSERT_TRUE
    (
        runTime().foundObject<particleMassLedger>("grains:massLedger")
    );
    EXPECT_EQ
    (
        &runTime().lookupObject<particleMassLedger>("grains:massLedger"),
        &grains
    );
    EXPECT_EQ
    (
        runTime().lookupObject<particleMassLedger>
        (
            "fluid:massLedger"
        ).species(),
        wordList({"water"})
    );
}


TEST(massLedger, restartRoundTripIsExact)
{
    const tmpCase tc;
    const fileName& dir = tc.dir;
    const wordList slots({"SRZ", "FRZ", "outOfDomain"});

    scalarList fedMass(2), srzMass(2);
    {
        autoPtr<Time> runTime(makeTime(dir));
        particleMassLedger ledger
        (
            runTime(), "grains", wordList({"PET", "PP"}), slots
        );

        Random rnd(7);
        for (label i = 0; i < 5000; ++i)
        {
            const label s = i % 2;
            const scalar d = rnd.position<scalar>(0.003, 0.004);
            const scalar m = (s ? 950.0 : 1350.0)*constant::mathematical::pi
                /6*d*d*d;
            ledger.recordFed(s, m);
            if (i % 3 == 0)
            {
                ledger.recordRemoved(0, s, m);
            }
        }
        fedMass[0] = ledger.fed(0).mass();
        fedMass[1] = ledger.fed(1).mass();
        srzMass[0] = ledger.removed(0, 0).mass();
        srzMass[1] = ledger.removed(0, 1).mass();

        // Written at a write time by Time's registry, as runTime.write()
        // does in the solver
        runTime().setTime(0.3, 3);
        ASSERT_TRUE(runTime().writeNow());
        ASSERT_TRUE(isFile(dir/"0.3"/"grains"/"massLedger"));
        EXPECT_FALSE(isFile(dir/"0.3"/"grains"/"grains:massLedger"));
    }

    // The file is a plain dictionary
    {
        IFstream is(dir/"0.3"/"grains"/"massLedger");
        const dictionary d(is);
        EXPECT_EQ(d.get<wordList>("species"), wordList({"PET", "PP"}));
        EXPECT_EQ(d.get<wordList>("slots"), slots);
        EXPECT_EQ
        (
            d.subDict("removed").subDict("SRZ").get<labelList>("count")[0]
          + d.subDict("removed").subDict("SRZ").get<labelList>("count")[1],
            1667
        );
    }

    // Restart from the latest time (0.3)
    {
        autoPtr<Time> runTime(makeTime(dir));
        ASSERT_EQ(runTime().timeName(), "0.3");
        particleMassLedger ledger
        (
            runTime(), "grains", wordList({"PET", "PP"}), slots
        );
        EXPECT_TRUE(ledger.restarted());
        // bit for bit
        EXPECT_EQ(ledger.fed(0).mass(), fedMass[0]);
        EXPECT_EQ(ledger.fed(1).mass(), fedMass[1]);
        EXPECT_EQ(ledger.removed(0, 0).mass(), srzMass[0]);
        EXPECT_EQ(ledger.removed(0, 1).mass(), srzMass[1]);
        EXPECT_EQ(ledger.fed(0).count() + ledger.fed(1).count(), 5000);
        EXPECT_EQ(ledger.removed(1, 0).count(), 0);
    }

    // A restart with another zone set: matched by name, new zones empty
    {
        autoPtr<Time> runTime(makeTime(dir));
        particleMassLedger ledger
        (
            runTime(), "grains", wordList({"PET", "PP", "glass"}),
            wordList({"trap", "SRZ", "outOfDomain"})
        );
        EXPECT_TRUE(ledger.restarted());
        EXPECT_EQ(ledger.removed(1, 0).mass(), srzMass[0]);
        EXPECT_EQ(ledger.removed(0, 0).count(), 0);
        EXPECT_EQ(ledger.fed(2).count(), 0);
        EXPECT_EQ(ledger.fed(1).mass(), fedMass[1]);
    }
}


TEST(massLedger, restartNeedsMatchingSpecies)
{
    const tmpCase tc;
    const fileName& dir = tc.dir;
    {
        autoPtr<Time> runTime(makeTime(dir));
        particleMassLedger ledger
        (
            runTime(), "fluid", wordList({"water"}),
            wordList({"outOfDomain"})
        );
        ledger.recordInitial(0, 1.0);
        runTime().setTime(1, 10);
        ledger.write();
    }

    FatalIOError.throwExceptions();
    FatalError.throwExceptions();
    {
        autoPtr<Time> runTime(makeTime(dir));
        try
        {
            particleMassLedger ledger
            (
                runTime(), "fluid", wordList({"oil"}),
                wordList({"outOfDomain"})
            );
            FAIL() << "no error for books of another species";
        }
        catch (const Foam::IOerror& err)
        {
            EXPECT_NE(std::string(err.message()).find("water"),
                std::string::npos) << err.message();
        }
    }
    FatalIOError.dontThrowExceptions();
    FatalError.dontThrowExceptions();

    // Books of an earlier time are not taken for the start time's
    {
        autoPtr<Time> runTime(makeTime(dir));
        runTime().setTime(2, 20);
        particleMassLedger ledger
        (
            runTime(), "fluid", wordList({"water"}),
            wordList({"outOfDomain"})
        );
        EXPECT_FALSE(ledger.restarted());
    }
}


// * * * * * * * * * * * * * * * * * Feed  * * * * * * * * * * * * * * * * * //

namespace
{

const char* const feedDict =
    "inlet"
    "{"
    "    region { type box; min (0 0 0); max (0.1 0.05 0.1); }"
    "    volumeFlowRate 2.07e-3;"
    "    start 1;"
    "    interval 0.09;"
    "    U (0 -0.5 0);"
    "}";

} // End anonymous namespace


TEST(latticeFeed, scheduleFollowsTheRate)
{
    const tmpCase tc;
    autoPtr<Time> runTime(makeTime(tc.dir));
    const scalar dx = 0.01;
    const latticeFeed feed
    (
        dictFrom(feedDict).subDict("inlet"), runTime(), dx,
        vector(0, -9.81, 0)
    );

    EXPECT_EQ(feed.name(), "inlet");
    EXPECT_EQ(feed.capacity(), 10*5*10);
    EXPECT_EQ(feed.U(), vector(0, -0.5, 0));

    EXPECT_EQ(feed.nChunks(0.5), 0);
    EXPECT_EQ(feed.nChunks(1 - 1e-6), 0);
    EXPECT_EQ(feed.nChunks(1), 1);
    EXPECT_EQ(feed.nChunks(1.0899999999), 1);
    EXPECT_EQ(feed.nChunks(1 + 0.09), 2);
    // a time accumulated step by step misses t_k by round-off
    scalar t = 0;
    for (label i = 0; i < 109; ++i)
    {
        t += 0.01;
    }
    EXPECT_EQ(feed.nChunks(t), 2) << t;

    // 0.1863 litre per chunk = 186.3 particles of 1 cm3: the chunks
    // alternate 186/187 and the total follows the rate
    label total = 0;
    for (label k = 0; k < 100; ++k)
    {
        const label nk = feed.chunkSize(k);
        EXPECT_TRUE(nk == 186 || nk == 187) << nk;
        total += nk;
    }
    EXPECT_EQ(total, feed.nParticles(100));
    EXPECT_NEAR(total*pow3(dx), 2.07e-3*100*0.09, pow3(dx));
}


TEST(latticeFeed, stepsAndRestartsFeedTheSame)
{
    const tmpCase tc;
    autoPtr<Time> runTime(makeTime(tc.dir));
    const latticeFeed feed
    (
        dictFrom(feedDict).subDict("inlet"), runTime(), 0.01,
        vector(0, -9.81, 0)
    );

    // One go from 0 to 2.05 s
    DynamicList<point> all;
    const label nAll = feed.inject(0, 2.05, all);
    EXPECT_EQ(nAll, feed.nParticles(12));     // t_k = 1, 1.09, .., 1.99
    EXPECT_EQ(all.size(), nAll);

    // Steps of an uneven dt, with a "restart" half way (a fresh feed)
    DynamicList<point> stepped;
    scalar t = 0;
    label nStepped = 0;
    const scalar dts[3] = {0.0007, 0.0013, 0.0011};
    label i = 0;
    while (t < 1.5)
    {
        const scalar t1 = t + dts[i++ % 3];
        nStepped += feed.inject(t, t1, stepped);
        t = t1;
    }
    const latticeFeed restarted
    (
        dictFrom(feedDict).subDict("inlet"), runTime(), 0.01,
        vector(0, -9.81, 0)
    );
    while (t < 2.05 - 1e-12)
    {
        const scalar t1 = min(t + dts[i++ % 3], 2.05);
        nStepped += restarted.inject(t, t1, stepped);
        t = t1;
    }
    EXPECT_EQ(nStepped, nAll);
    ASSERT_EQ(stepped.size(), all.size());
    forAll(all, j)
    {
        EXPECT_EQ(stepped[j], all[j]);
    }
}


TEST(latticeFeed, fillsFromTheTopAndStops)
{
    const tmpCase tc;
    autoPtr<Time> runTime(makeTime(tc.dir));
    dictionary d(dictFrom(feedDict).subDict("inlet"));
    d.set("end", 1.2);
    d.set("volumeFlowRate", 0.5e-3);            // 45 particles per chunk
    const latticeFeed feed(d, runTime(), 0.01, vector(0, -9.81, 0));

    DynamicList<point> pts;
    feed.inject(0.9, 1.0, pts);
    ASSERT_EQ(pts.size(), 45);
    // top layer (y = 0.045) holds 100 points: all 45 in it
    for (const point& p : pts)
    {
        EXPECT_NEAR(p.y(), 0.045, 1e-12);
    }

    // no chunk after 'end' (t_k = 1, 1.09, 1.18 only)
    DynamicList<point> later;
    EXPECT_EQ(feed.inject(1.0, 5.0, later), feed.nParticles(3) - 45);
    EXPECT_EQ(feed.nChunks(5.0), 3);

    // gravity along -z: the top is the highest z
    const latticeFeed sideways(d, runTime(), 0.01, vector(0, 0, -9.81));
    DynamicList<point> s;
    sideways.inject(0.9, 1.0, s);
    for (const point& p : s)
    {
        EXPECT_NEAR(p.z(), 0.095, 1e-12);
    }
}


TEST(latticeFeed, badInputIsReported)
{
    const tmpCase tc;
    autoPtr<Time> runTime(makeTime(tc.dir));

    FatalIOError.throwExceptions();
    FatalError.throwExceptions();

    dictionary d(dictFrom(feedDict).subDict("inlet"));

    // a chunk larger than the region
    d.set("volumeFlowRate", 1.0);
    try
    {
        latticeFeed f(d, runTime(), 0.01, vector(0, -9.81, 0));
        FAIL() << "no error for a chunk larger than its region";
    }
    catch (const Foam::IOerror& err)
    {
        EXPECT_NE(std::string(err.message()).find("enlarge"),
            std::string::npos) << err.message();
    }

    d.set("volumeFlowRate", 1e-3);
    d.set("interval", 0);
    EXPECT_THROW
    (
        latticeFeed f(d, runTime(), 0.01, vector(0, -9.81, 0)),
        Foam::IOerror
    );

    d.set("interval", 0.09);
    d.remove("start");
    EXPECT_THROW
    (
        latticeFeed f(d, runTime(), 0.01, vector(0, -9.81, 0)),
        Foam::IOerror
    );

    FatalIOError.dontThrowExceptions();
    FatalError.dontThrowExceptions();
}


TEST(runProgress, oneLineReportsAtTheirWallClockInterval)
{
    tmpCase c("progressInterval 0.2;");
    autoPtr<Time> runTime(makeTime(c.dir));
    runProgress progress(*runTime);
    const List<Tuple2<word, label>> counts(1, Tuple2<word, label>("fluid", 42));

    EXPECT_FALSE(progress.due());
    const scalar t0 = progress.elapsed();
    while (progress.elapsed() - t0 < 0.25)
    {}
    ASSERT_TRUE(progress.due());

    OStringStream os;
    progress.step();
    progress.report(os, counts, true);
    const std::string line(os.str());
    EXPECT_NE(line.find("Progress: Time = "), std::string::npos) << line;
    EXPECT_NE(line.find("fluid = 42"), std::string::npos) << line;
    EXPECT_NE(line.find("left = "), std::string::npos) << line;
    // One line, and not due again right after it
    EXPECT_EQ(std::count(line.begin(), line.end(), '\n'), 1) << line;
    EXPECT_FALSE(progress.due());

    // 0: no one-line reports; a negative interval is refused
    tmpCase off("progressInterval 0;");
    autoPtr<Time> offTime(makeTime(off.dir));
    EXPECT_FALSE(runProgress(*offTime).due());

    tmpCase bad("progressInterval -1;");
    autoPtr<Time> badTime(makeTime(bad.dir));
    FatalIOError.throwExceptions();
    EXPECT_THROW(runProgress p(*badTime), Foam::IOerror);
    FatalIOError.dontThrowExceptions();
}


// ************************************************************************* //
