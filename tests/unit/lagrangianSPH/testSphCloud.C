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
    Tests of the SPH fluid (sphCloud): zero viscous force for a rigid
    translation, momentum conservation of the pair forces, thread-count
    independence, restart equivalence, removal of particles that leave the
    domain, the NaN/density check, and bad input.

\*---------------------------------------------------------------------------*/

#include "writeLastGoodState.H"
#include <gtest/gtest.h>

#include "sphTestCase.H"
#include "cubicSpline.H"
#include <random>

#ifdef _OPENMP
    #include <omp.h>
#endif

using namespace Foam;

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace
{

//- Perturb velocities and densities of a cloud (then updateRates())
void randomise(sphCloud& fluid, const scalar du, const scalar drho)
{
    std::mt19937 gen(17);
    std::uniform_real_distribution<double> u(-1, 1);
    forAll(fluid.U(), i)
    {
        fluid.U()[i] = du*vector(u(gen), u(gen), u(gen));
        fluid.rho()[i] = fluid.rho0()*(1 + drho*u(gen));
    }
    fluid.updateRates();
}


const std::string tankWalls("tank { file \"tank.stl\"; }");

//- A small dam break in a closed tank (walls in constant/triSurface)
fileName damBreakCase
(
    const label writeInterval,
    const std::string& from,
    const std::string& extra = ""
)
{
    const fileName dir
    (
        sphTest::makeCase
        (
            // minParallelSize 0: the pair loops of this small cloud run
            // on all threads (threadCountIndependent)
            sphTest::fluidDict
            (
                "cubicSpline",
                "wallForce { D 5; } minParallelSize 0; " + extra,
                "min (0 0 0); max (0.05 0.04 0.1);"
            ),
            vector(0, 0, -9.81),
            1e-4,
            writeInterval,
            from
        )
    );
    sphTest::writeBoxStl
    (
        dir/"constant"/"triSurface"/"tank.stl",
        point(-0.005, -0.005, -0.005),
        point(0.2, 0.045, 0.2),
        false
    );
    return dir;
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

TEST(sphCloud, createsLatticeFromDictionary)
{
    const fileName dir(sphTest::makeCase(sphTest::fluidDict()));
    autoPtr<Time> runTime(sphTest::makeTime(dir));
    autoPtr<wallList> walls(sphTest::makeWalls(*runTime, ""));
    sphCloud fluid(*runTime, *walls);

    // 0.1 x 0.08 x 0.12 at dx 0.01
    EXPECT_EQ(fluid.size(), 10*8*12);
    EXPECT_EQ(fluid.name(), word("fluid"));
    EXPECT_DOUBLE_EQ(fluid.h(), 0.013);
    EXPECT_DOUBLE_EQ(fluid.c(), 15);
    EXPECT_DOUBLE_EQ(fluid.mass()[0], 1000*1e-6);
    EXPECT_TRUE(runTime->foundObject<sphCloud>("fluid"));

    // Global ids are a permutation of 0..N-1
    labelList ids(fluid.ids());
    Foam::sort(ids);
    forAll(ids, i)
    {
        EXPECT_EQ(ids[i], i);
    }

    // Uncoupled: eps = 1, no interaction force, at rest with p = 0
    EXPECT_EQ(min(fluid.eps()), 1);
    EXPECT_EQ(max(mag(fluid.fInt())), 0);
    EXPECT_EQ(max(mag(fluid.p())), 0);
}


TEST(sphCloud, holdFluidDensityKeepsPressureAndMass)
{
    // A coupling update lowers eps (grains moved in): rhoBar follows, the
    // fluid's own density and pressure do not jump, the mass stays
    const fileName dir(sphTest::makeCase(sphTest::fluidDict()));
    autoPtr<Time> runTime(sphTest::makeTime(dir));
    autoPtr<wallList> walls(sphTest::makeWalls(*runTime, ""));
    sphCloud fluid(*runTime, *walls);
    randomise(fluid, 0, 0.01);

    const scalarField rhoBar0(fluid.rho());
    const scalarField mass0(fluid.mass());
    const scalarField epsOld(fluid.eps());
    forAll(fluid.eps(), i)
    {
        fluid.eps()[i] = 1 - 0.5*scalar(i % 7)/7;
    }
    fluid.holdFluidDensity(epsOld);
    forAll(fluid.eps(), i)
    {
        const scalar eps = fluid.eps()[i];
        EXPECT_NEAR(fluid.rho()[i], eps*rhoBar0[i], 1e-12*rhoBar0[i]);
        EXPECT_NEAR(fluid.rho()[i]/eps, rhoBar0[i], 1e-12*rhoBar0[i]);
        EXPECT_EQ(fluid.mass()[i], mass0[i]);
    }

    // A wrong-sized old field is a fatal error
    FatalError.throwExceptions();
    EXPECT_THROW
    (
        fluid.holdFluidDensity(scalarField(fluid.size() + 1, 1)),
        Foam::error
    );
    FatalError.dontThrowExceptions();
}


TEST(sphCloud, rigidTranslationHasNoViscousForce)
{
    // Uniform velocity: u_ab = 0, so the Morris term must vanish exactly
    // whatever nu, also with a non-uniform pressure field
    scalarField dUdtNu[2];
    const char* nus[2] = {"nu 0;", "nu 0.01;"};
    for (label k = 0; k < 2; ++k)
    {
        std::string d(sphTest::fluidDict());
        d.replace(d.find("nu 1e-6;"), 8, nus[k]);
        const fileName dir(sphTest::makeCase(d));
        autoPtr<Time> runTime(sphTest::makeTime(dir));
        autoPtr<wallList> walls(sphTest::makeWalls(*runTime, ""));
        sphCloud fluid(*runTime, *walls);

        randomise(fluid, 0, 0.01);
        const vector U0(0.7, -0.3, 1.1);
        fluid.U() = U0;
        fluid.updateRates();

        // Continuity sees no relative velocity either
        EXPECT_EQ(max(mag(fluid.drhodt())), 0);

        dUdtNu[k].setSize(3*fluid.size());
        forAll(fluid.dUdt(), i)
        {
            for (direction c = 0; c < 3; ++c)
            {
                dUdtNu[k][3*i + c] = fluid.dUdt()[i][c];
            }
        }
    }
    EXPECT_GT(max(mag(dUdtNu[0])), 1);     // pressure forces do act
    EXPECT_EQ(max(mag(dUdtNu[1] - dUdtNu[0])), 0);
}


TEST(sphCloud, pairForcesConserveMomentum)
{
    for (const char* kernel : {"cubicSpline", "wendlandC2"})
    {
        SCOPED_TRACE(kernel);
        std::string d(sphTest::fluidDict(kernel));
        d.replace(d.find("nu 1e-6;"), 8, "nu 0.05;");
        const fileName dir(sphTest::makeCase(d));
        autoPtr<Time> runTime(sphTest::makeTime(dir));
        autoPtr<wallList> walls(sphTest::makeWalls(*runTime, ""));
        sphCloud fluid(*runTime, *walls);

        randomise(fluid, 1, 0.02);

        // Without gravity, walls or coupling the pair forces sum to zero
        vector total(Zero);
        scalar scale = 0;
        forAll(fluid.dUdt(), i)
        {
            total += fluid.mass()[i]*fluid.dUdt()[i];
            scale += fluid.mass()[i]*mag(fluid.dUdt()[i]);
        }
        EXPECT_GT(scale, 0);
        EXPECT_LT(mag(total), 1e-12*scale);

        // The density rate of a rigid rotation is zero to first order,
        // of a random field not, and is finite
        EXPECT_TRUE(std::isfinite(sum(fluid.drhodt())));
    }
}


TEST(sphCloud, threadCountIndependent)
{
#ifdef _OPENMP
    const int nThreads0 = omp_get_max_threads();
    List<vectorField> X(2), U(2);
    List<scalarField> R(2);

    for (int t = 0; t < 2; ++t)
    {
        omp_set_num_threads(t + 1);
        const fileName dir(damBreakCase(1000000, "startTime"));
        autoPtr<Time> runTime(sphTest::makeTime(dir));
        autoPtr<wallList> walls
        (
            sphTest::makeWalls(*runTime, tankWalls)
        );
        sphCloud fluid(*runTime, *walls);
        // The threaded loops, not one thread twice
        ASSERT_EQ(fluid.nThreads(), label(t + 1));
        for (label s = 0; s < 60; ++s)
        {
            sphTest::step(*runTime, *walls, fluid);
        }

        // By global id (storage order follows the positions' binning)
        const labelList& ids = fluid.ids();
        X[t].setSize(ids.size());
        U[t].setSize(ids.size());
        R[t].setSize(ids.size());
        forAll(ids, i)
        {
            ASSERT_TRUE(ids[i] >= 0 && ids[i] < ids.size());
            X[t][ids[i]] = fluid.positions()[i];
            U[t][ids[i]] = fluid.U()[i];
            R[t][ids[i]] = fluid.rho()[i];
        }
    }
    omp_set_num_threads(nThreads0);

    // The symmetric pair loops add the contributions of the pairs that
    // straddle two threads' particles in another order (each thread sums
    // into its own window, the windows are added in thread order): the
    // runs agree to round-off, amplified a little by 60 steps, not bit
    // for bit.  Each run is deterministic for its thread count.
    ASSERT_EQ(X[0].size(), X[1].size());
    const scalar uScale = max(mag(U[0]));
    EXPECT_GT(uScale, 0.01);     // it did move
    EXPECT_LT(max(mag(X[0] - X[1])), 1e-12);     // m, box of 0.2 m
    EXPECT_LT(max(mag(U[0] - U[1])), 1e-10*uScale);
    EXPECT_LT(max(mag(R[0] - R[1])), 1e-10*max(R[0]));
#else
    GTEST_SKIP() << "built without OpenMP";
#endif
}


namespace
{

//- Run nSteps, and nSteps/2 + restart + nSteps/2: the same state, bit for
//  bit (extra: more entries of sphProperties)
void checkRestart(const std::string& extra)
{
    const label nSteps = 80;

    // A: one run of nSteps, writing at nSteps/2 as B does
    vectorField XA, UA;
    scalarField RA;
    labelList IA;
    {
        const fileName dir(damBreakCase(nSteps/2, "startTime", extra));
        autoPtr<Time> runTime(sphTest::makeTime(dir));
        autoPtr<wallList> walls(sphTest::makeWalls(*runTime, tankWalls));
        sphCloud fluid(*runTime, *walls);
        for (label s = 0; s < nSteps; ++s)
        {
            sphTest::step(*runTime, *walls, fluid);
        }
        XA = fluid.positions();
        UA = fluid.U();
        RA = fluid.rho();
        IA = fluid.ids();
    }

    // B: nSteps/2, written; then C: restart from latestTime, nSteps/2 more
    const fileName dir(damBreakCase(nSteps/2, "latestTime", extra));
    {
        autoPtr<Time> runTime(sphTest::makeTime(dir));
        autoPtr<wallList> walls(sphTest::makeWalls(*runTime, tankWalls));
        sphCloud fluid(*runTime, *walls);
        for (label s = 0; s < nSteps/2; ++s)
        {
            sphTest::step(*runTime, *walls, fluid);
        }
        ASSERT_TRUE(isFile(dir/runTime->timeName()/"fluid"/"positions"));
    }
    {
        autoPtr<Time> runTime(sphTest::makeTime(dir));
        EXPECT_GT(runTime->value(), 0);
        autoPtr<wallList> walls(sphTest::makeWalls(*runTime, tankWalls));
        sphCloud fluid(*runTime, *walls);
        for (label s = 0; s < nSteps/2; ++s)
        {
            sphTest::step(*runTime, *walls, fluid);
        }

        ASSERT_EQ(fluid.size(), XA.size());
        EXPECT_EQ(fluid.ids(), IA);
        EXPECT_EQ(max(mag(fluid.positions() - XA)), 0);
        EXPECT_EQ(max(mag(fluid.U() - UA)), 0);
        EXPECT_EQ(max(mag(fluid.rho() - RA)), 0);
        EXPECT_GT(max(mag(UA)), 0.01);
    }
}

} // End anonymous namespace


TEST(sphCloud, restartContinuesExactly)
{
    checkRestart("");
}


TEST(sphCloud, restartContinuesExactlyWithDeltaSph)
{
    // The density sweep uses the gradients of the last force sweep: they
    // are a restart field (gradRho)
    checkRestart("densityDiffusion { type deltaSPH; delta 0.1; }");
}


TEST(sphCloud, restartContinuesExactlyWithSparseMoments)
{
    // The moment matrix of every 3rd force sweep is not a restart field:
    // it is summed afresh after each write time (40 steps, not a multiple
    // of 3), in the continued run as in the restarted one
    checkRestart
    (
        "densityDiffusion { type deltaSPH; delta 0.1;"
        " renormalisationInterval 3; }"
    );
}


TEST(sphCloud, removesParticlesLeavingTheDomain)
{
    const fileName dir
    (
        sphTest::makeCase
        (
            sphTest::fluidDict
            (
                "cubicSpline",
                "domain { min (-1 -1 -0.001); max (1 1 1); }"
            ),
            vector(0, 0, -9.81),
            1e-3
        )
    );
    autoPtr<Time> runTime(sphTest::makeTime(dir));
    autoPtr<wallList> walls(sphTest::makeWalls(*runTime, ""));
    sphCloud fluid(*runTime, *walls);
    const label n0 = fluid.size();

    // No floor: the lowest layer (z = 0.005) falls out within 40 ms
    for (label s = 0; s < 40; ++s)
    {
        sphTest::step(*runTime, *walls, fluid);
    }
    EXPECT_GT(fluid.nRemoved(), 0);
    EXPECT_EQ(fluid.size() + fluid.nRemoved(), n0);
    EXPECT_GE(min(fluid.positions().component(vector::Z)), -0.001);
    EXPECT_EQ(fluid.ids().size(), fluid.size());
}


TEST(sphCloud, nonPhysicalDensityStopsWithIdAndTime)
{
    const fileName dir(sphTest::makeCase(sphTest::fluidDict()));
    autoPtr<Time> runTime(sphTest::makeTime(dir));
    autoPtr<wallList> walls(sphTest::makeWalls(*runTime, ""));
    sphCloud fluid(*runTime, *walls);
    // as the solver does
    fluid.onNonPhysicalState([&runTime]{ writeLastGoodState(*runTime); });

    sphTest::step(*runTime, *walls, fluid);
    const label victim = 37;
    const label victimId = fluid.ids()[victim];
    fluid.rho()[victim] = std::nan("");

    FatalError.throwExceptions();
    bool caught = false;
    try
    {
        sphTest::step(*runTime, *walls, fluid);
    }
    catch (const Foam::error& err)
    {
        caught = true;
        const std::string msg(err.message());
        EXPECT_NE(msg.find("id " + std::to_string(victimId)),
            std::string::npos) << msg;
        EXPECT_NE(msg.find("time 0.0002"), std::string::npos) << msg;
    }
    FatalError.dontThrowExceptions();
    EXPECT_TRUE(caught);

    // The last good state, t = 1e-4, was written
    EXPECT_TRUE(isFile(dir/"0.0001"/"fluid"/"positions"));
    EXPECT_TRUE(isFile(dir/"0.0001"/"fluid"/"rho"));
    // as a complete time a restart can start from
    EXPECT_TRUE(isFile(dir/"0.0001"/"uniform"/"time"));
}


TEST(sphCloud, missingEntryNamesFileAndKeyword)
{
    std::string d(sphTest::fluidDict());
    d.replace(d.find("hdx 1.3;"), 8, "");
    const fileName dir(sphTest::makeCase(d));
    autoPtr<Time> runTime(sphTest::makeTime(dir));
    autoPtr<wallList> walls(sphTest::makeWalls(*runTime, ""));

    FatalIOError.throwExceptions();
    bool caught = false;
    try
    {
        sphCloud fluid(*runTime, *walls);
    }
    catch (const Foam::IOerror& err)
    {
        caught = true;
        const std::string msg(err.message());
        EXPECT_NE(msg.find("hdx"), std::string::npos) << msg;
        EXPECT_NE(std::string(err.ioFileName()).find("sphProperties"),
            std::string::npos) << err.ioFileName();
    }
    FatalIOError.dontThrowExceptions();
    EXPECT_TRUE(caught);
}


TEST(sphCloud, timeStepCriteria)
{
    const fileName dir
    (
        sphTest::makeCase
        (
            sphTest::fluidDict
            (
                "cubicSpline",
                "timeStep { CFL 0.25; viscous 0.125; force 0.25; }"
            ),
            vector(0, 0, -9.81)
        )
    );
    autoPtr<Time> runTime(sphTest::makeTime(dir));
    autoPtr<wallList> walls(sphTest::makeWalls(*runTime, ""));
    sphCloud fluid(*runTime, *walls);

    // At rest and unloaded except by gravity: the acoustic CFL, or the
    // force criterion if the free fall limits more
    const scalar h = fluid.h();
    const scalar aMax = max(mag(fluid.dUdt()));
    const scalar expect =
        min(0.25*h/fluid.c(), 0.25*std::sqrt(h/aMax));
    EXPECT_NEAR(fluid.maxDeltaT(), expect, 1e-12*expect);
}


namespace
{

//- One fluid particle at z = 0.025 over a plane floor at z = 0 (no
//  gravity, no neighbours: the wall force alone), thrown down at speed v,
//  with the given extra entries of sphProperties
struct floorCase
{
    autoPtr<Time> runTime;
    autoPtr<wallList> walls;
    autoPtr<sphCloud> fluid;

    floorCase(const std::string& extra, const scalar v)
    {
        const fileName dir
        (
            sphTest::makeCase
            (
                sphTest::fluidDict
                (
                    "cubicSpline",
                    "wallForce { D 2.25; }\n" + extra,
                    "min (0 0 0.02); max (0.01 0.01 0.03);"
                )
            )
        );
        sphTest::writeBoxStl
        (
            dir/"constant"/"triSurface"/"floor.stl",
            point(-1, -1, -0.1),
            point(1, 1, 0),
            false
        );
        runTime = sphTest::makeTime(dir);
        walls =
            sphTest::makeWalls(*runTime, "floor { file \"floor.stl\"; }");
        fluid.reset(new sphCloud(*runTime, *walls));
        if (fluid->size() == 1)
        {
            fluid->U()[0] = vector(0, 0, -v);
            fluid->updateRates();
        }
    }
};


//- Speed after one particle, thrown at 5 m/s onto a plane wall (no
//  gravity, no neighbours: the wall force alone), has bounced back out of
//  the wall's range, with the time step of maxDeltaT; also the smallest
//  and largest step taken
scalar reboundSpeed
(
    const std::string& timeStep,
    scalar& dtMin,
    scalar& dtMax
)
{
    // From z = 0.025, two centimetres above the force's range r0 = dx/2
    floorCase c(timeStep, 5);
    Time& runTime = *c.runTime;
    sphCloud& fluid = *c.fluid;
    EXPECT_EQ(fluid.size(), 1);

    dtMin = GREAT;
    dtMax = 0;
    for (label step = 0; step < 100000; ++step)
    {
        const scalar dt = fluid.maxDeltaT();
        dtMin = min(dtMin, dt);
        dtMax = max(dtMax, dt);
        runTime.setDeltaT(dt);
        ++runTime;
        fluid.evolve();
        if (fluid.U()[0].z() > 0 && fluid.positions()[0].z() > 0.0052)
        {
            return mag(fluid.U()[0]);
        }
    }
    ADD_FAILURE() << "the particle did not come back";
    return 0;
}

} // End anonymous namespace


TEST(sphCloud, wallContactTimeStepKeepsTheRebound)
{
    // The repulsive wall is conservative: the particle should leave it as
    // fast as it came.  Its force changes over r/13, not h, so the force
    // criterion alone leaves omega dt of order 1 in the contact, and
    // leapfrog gains energy there (measured: 5.44 m/s out for 5 in).  The
    // wall bound (omega dt <= wall) turns that into a small loss that
    // vanishes with the coefficient (first order: the step changes within
    // the contact); measured -2.9 % at 0.5, -1.2 % at 0.25, -0.3 % at 0.1
    scalar dtMin, dtMax;
    const scalar v = 5;
    const scalar bounded =
        reboundSpeed("timeStep { wall 0.5; }", dtMin, dtMax);
    Info<< "rebound at 5 m/s with the wall bound 0.5: " << bounded
        << " m/s, steps " << dtMin << " .. " << dtMax << endl;
    EXPECT_LE(bounded, v*(1 + 1e-3));       // no energy from the wall
    EXPECT_GE(bounded, 0.96*v);
    EXPECT_LT(dtMin, 0.5*dtMax);            // the bound acted

    const scalar fine = reboundSpeed("timeStep { wall 0.1; }", dtMin, dtMax);
    Info<< "with the wall bound 0.1: " << fine << " m/s" << endl;
    EXPECT_NEAR(fine, v, 0.005*v);

    const scalar unbounded =
        reboundSpeed("timeStep { wall 1e6; }", dtMin, dtMax);
    Info<< "without it: " << unbounded << " m/s, steps " << dtMin << " .. "
        << dtMax << endl;
    EXPECT_GT(unbounded, v*(1 + 1e-3));     // what the bound prevents
}


TEST(sphCloud, driftThroughWallIsUndone)
{
    // A drift longer than the wall force's reach (which only a
    // non-physically fast particle takes) would carry a particle through
    // the wall, beyond which the repulsion pushes it further out and the
    // fluid is lost.  The drift is undone and the velocity reflected, as
    // the repulsive force would have done.
    // From z = 0.025 at 500 m/s with a fixed step of 1.5e-4 s: the first
    // half drift (37.5 mm) ends 12.5 mm below the floor
    const scalar v = 500;
    floorCase c("", v);
    Time& runTime = *c.runTime;
    sphCloud& fluid = *c.fluid;
    ASSERT_EQ(fluid.size(), 1);
    for (label step = 0; step < 3; ++step)
    {
        runTime.setDeltaT(1.5e-4);
        ++runTime;
        fluid.evolve();
        ASSERT_EQ(fluid.size(), 1);
        EXPECT_GT(fluid.positions()[0].z(), 0) << "step " << step;
    }
    EXPECT_EQ(fluid.nWallCrossings(), 1);

    // Back up at the speed it came (the floor's force acts within
    // r0 = dx/2 = 5 mm only, and the particle stayed beyond it; three
    // steps keep it inside the case's domain)
    EXPECT_NEAR(fluid.U()[0].z(), v, 1e-9*v);
    EXPECT_NEAR(fluid.positions()[0].z(), 0.025 + 2.5*1.5e-4*v, 1e-9);
}



namespace
{

//- The small dam break in its tank, the tank turning about y at omega
//  rad/s (at 2 rad/s its corners move 11 mm in 400 steps, the floor under
//  the fluid about 8 mm, against a cache skin of h/2 = 6.5 mm: particles
//  search again as the wall moves): the state after nSteps, by id
struct turningTankRun
{
    vectorField X, U;
    scalarField R;
    sphCloud::timings timing;

    turningTankRun
    (
        const std::string& neighbourSearch,
        const label nSteps,
        const std::string& omega
    )
    {
        const fileName dir
        (
            damBreakCase(1000000, "startTime", neighbourSearch)
        );
        autoPtr<Time> runTime(sphTest::makeTime(dir));
        autoPtr<wallList> walls
        (
            sphTest::makeWalls
            (
                *runTime,
                "tank { file \"tank.stl\"; "
                "solidBodyMotionFunction rotatingMotion; "
                "origin (0.1 0.02 0.1); axis (0 1 0); omega " + omega + "; }"
            )
        );
        sphCloud fluid(*runTime, *walls);
        for (label s = 0; s < nSteps; ++s)
        {
            sphTest::step(*runTime, *walls, fluid);
        }
        const labelList& ids = fluid.ids();
        X.setSize(ids.size());
        U.setSize(ids.size());
        R.setSize(ids.size());
        forAll(ids, i)
        {
            X[ids[i]] = fluid.positions()[i];
            U[ids[i]] = fluid.U()[i];
            R[ids[i]] = fluid.rho()[i];
        }
        timing = fluid.timing();
    }
};

} // End anonymous namespace


TEST(sphCloud, wallCacheGivesTheContactsOfASearch)
{
    // A particle at a wall keeps the triangles within its query radius +
    // wallCacheSkin and uses them while it has moved less than that skin
    // relative to each wall (here the walls turn): a superset of the
    // triangles a search would find, taken in the same order, so the
    // contacts and the run are the same bit for bit, with a fraction of
    // the octree searches
    for (const std::string skin : {"wallSkin 2;", "wallSkin 0.25;"})
    {
        SCOPED_TRACE(skin);
        const turningTankRun searched
        (
            "neighbourSearch { " + skin + " wallCacheSkin 0; }", 400, "2"
        );
        const turningTankRun cached
        (
            "neighbourSearch { " + skin + " }", 400, "2"
        );

        ASSERT_EQ(searched.X.size(), cached.X.size());
        EXPECT_GT(max(mag(cached.U)), 0.01);
        EXPECT_EQ(max(mag(cached.X - searched.X)), 0);
        EXPECT_EQ(max(mag(cached.U - searched.U)), 0);
        EXPECT_EQ(max(mag(cached.R - searched.R)), 0);

        // Every query searched without the cache; with it, a particle at
        // the floor searches again only after moving h/2 relative to it
        // (measured: 22 % and 18 % of the queries searched)
        EXPECT_GT(searched.timing.wallQueries, 1000);
        EXPECT_EQ(searched.timing.wallSearches, searched.timing.wallQueries);
        EXPECT_EQ(cached.timing.wallQueries, searched.timing.wallQueries);
        EXPECT_LT
        (
            cached.timing.wallSearches, 0.3*cached.timing.wallQueries
        );
        Info<< skin << " wall queries " << cached.timing.wallQueries
            << ", searched " << cached.timing.wallSearches << endl;
    }
}

// ************************************************************************* //
