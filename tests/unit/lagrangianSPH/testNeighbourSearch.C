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
    Neighbour search against brute force: the shared cellLinkedList and
    neighbourList (self lists with halo points appended after the local
    ones, cross lists), and the fluid's own pruned cell stencil, also
    after the particles have moved without a rebuild (the skin).

\*---------------------------------------------------------------------------*/

#include <gtest/gtest.h>

#include "cellLinkedList.H"
#include "neighbourList.H"
#include "sphTestCase.H"
#include "SortableList.H"
#include <random>
#ifdef _OPENMP
#include <omp.h>
#endif

using namespace Foam;

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace
{

//- Random points, clustered in part (a dense blob plus a sparse cloud)
pointField randomPoints(const label n, const unsigned seed)
{
    std::mt19937 gen(seed);
    std::uniform_real_distribution<double> u(0, 1);
    pointField pts(n);
    forAll(pts, i)
    {
        if (i % 3)
        {
            pts[i] = point(u(gen), 0.5*u(gen), 0.3*u(gen));
        }
        else
        {
            pts[i] = point(0.2 + 0.1*u(gen), 0.1 + 0.1*u(gen), 0.1*u(gen));
        }
    }
    return pts;
}


labelList sortedList(const labelUList& l)
{
    labelList s(l);
    Foam::sort(s);
    return s;
}


labelList bruteNeighbours
(
    const UList<point>& pts,
    const point& p,
    const scalar r,
    const label self
)
{
    DynamicList<label> result;
    forAll(pts, j)
    {
        if (j != self && magSqr(pts[j] - p) < r*r)
        {
            result.append(j);
        }
    }
    return labelList(result);
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

TEST(cellLinkedList, forAllWithinMatchesBruteForce)
{
    const pointField pts(randomPoints(3000, 1));
    const scalar r = 0.04;
    cellLinkedList cll(r);
    cll.build(pts);

    // Queries at the points and at points outside the grid
    pointField queries(SubList<point>(pts, 200));
    queries.append(point(-0.03, 0.2, 0.1));
    queries.append(point(1.02, 0.51, 0.31));

    forAll(queries, q)
    {
        DynamicList<label> found;
        cll.forAllWithin
        (
            pts, queries[q], r,
            [&](const label j, const vector& d, const scalar dSqr)
            {
                EXPECT_NEAR(dSqr, magSqr(d), 1e-15);
                found.append(j);
            }
        );
        const labelList brute(bruteNeighbours(pts, queries[q], r, -1));
        EXPECT_EQ(sortedList(found), brute) << "query " << q;
    }

    // sortedIndices is a permutation in cell order
    const labelList& s = cll.sortedIndices();
    ASSERT_EQ(s.size(), pts.size());
    labelList seen(pts.size(), Zero);
    for (label k = 0; k < s.size(); ++k)
    {
        ++seen[s[k]];
        if (k)
        {
            EXPECT_LE(cll.pointCell()[s[k - 1]], cll.pointCell()[s[k]]);
        }
    }
    EXPECT_EQ(min(seen), 1);
    EXPECT_EQ(max(seen), 1);
}


TEST(neighbourList, selfListWithHaloMatchesBruteForce)
{
    // Local points followed by halo points (another processor's): lists
    // are built for the local ones only, over local and halo points
    const pointField pts(randomPoints(2500, 2));
    const label nLocal = 1800;
    const scalar r = 0.035;

    cellLinkedList cll(r);
    cll.build(pts);
    neighbourList nl;
    nl.build(cll, pts, nLocal, r);

    ASSERT_EQ(nl.size(), nLocal);
    label nPairs = 0;
    bool sawHalo = false;
    for (label i = 0; i < nLocal; ++i)
    {
        labelList mine(SubList<label>(nl.neighbours(), nl.end(i) - nl.begin(i),
            nl.begin(i)));
        for (const label j : mine)
        {
            sawHalo = sawHalo || j >= nLocal;
        }
        EXPECT_EQ(sortedList(mine), bruteNeighbours(pts, pts[i], r, i))
            << "point " << i;
        nPairs += mine.size();
    }
    EXPECT_EQ(nl.nPairs(), nPairs);
    EXPECT_TRUE(sawHalo);

    // Rebuild after moving the points: storage is reused, lists correct
    pointField moved(pts);
    forAll(moved, i)
    {
        moved[i] += 0.01*vector(std::sin(3.0*i), std::cos(5.0*i), 0.3);
    }
    cll.build(moved);
    nl.build(cll, moved, nLocal, r);
    for (label i = 0; i < nLocal; i += 7)
    {
        labelList mine(SubList<label>(nl.neighbours(), nl.end(i) - nl.begin(i),
            nl.begin(i)));
        EXPECT_EQ(sortedList(mine), bruteNeighbours(moved, moved[i], r, i));
    }
}


TEST(neighbourList, crossListMatchesBruteForce)
{
    const pointField fluid(randomPoints(2000, 3));
    const pointField grains(randomPoints(300, 4));
    const scalar r = 0.05;

    cellLinkedList cll(r);
    cll.build(fluid);
    neighbourList nl;
    nl.buildCross(cll, fluid, grains, r);

    ASSERT_EQ(nl.size(), grains.size());
    forAll(grains, i)
    {
        labelList mine(SubList<label>(nl.neighbours(), nl.end(i) - nl.begin(i),
            nl.begin(i)));
        EXPECT_EQ(sortedList(mine), bruteNeighbours(fluid, grains[i], r, -1));
    }
}


TEST(neighbourList, listsDoNotDependOnTheThreadCount)
{
    // Each thread fills its own buffer for a block of query points and
    // the buffers are joined in thread order: the lists (their order too)
    // must be those of a serial build, for self and cross lists
    #ifdef _OPENMP
    const pointField pts(randomPoints(3000, 5));
    const pointField queries(randomPoints(700, 6));
    const scalar r = 0.04;
    cellLinkedList cll(r);
    cll.build(pts);

    const int nMax = omp_get_max_threads();
    labelList self1, start1, cross1, crossStart1;
    for (const int nt : {1, 2, 3, 5})
    {
        omp_set_num_threads(nt);
        neighbourList nl, nc;
        nl.build(cll, pts, 2500, r);
        nc.buildCross(cll, pts, queries, r);
        const labelList self(SubList<label>(nl.neighbours(), nl.nPairs()));
        const labelList cross(SubList<label>(nc.neighbours(), nc.nPairs()));
        if (nt == 1)
        {
            self1 = self;
            start1 = nl.start();
            cross1 = cross;
            crossStart1 = nc.start();
            EXPECT_GT(self1.size(), 10000);
            continue;
        }
        EXPECT_EQ(self, self1) << nt << " threads";
        EXPECT_EQ(nl.start(), start1) << nt << " threads";
        EXPECT_EQ(cross, cross1) << nt << " threads";
        EXPECT_EQ(nc.start(), crossStart1) << nt << " threads";
    }
    omp_set_num_threads(nMax);
    #else
    GTEST_SKIP() << "built without OpenMP";
    #endif
}


TEST(sphCloud, stencilMatchesBruteForce)
{
    // A jittered block of fluid in free fall with a shear: particles move
    // between rebuilds, the stencil must still find every neighbour
    const fileName dir
    (
        sphTest::makeCase
        (
            sphTest::fluidDict
            (
                "cubicSpline",
                "neighbourSearch { skin 0.5; }",
                "min (0 0 0); max (0.08 0.06 0.05);"
            ),
            vector(0, 0, -9.81),
            2e-4
        )
    );
    autoPtr<Time> runTime(sphTest::makeTime(dir));
    autoPtr<wallList> walls(sphTest::makeWalls(*runTime, ""));
    sphCloud fluid(*runTime, *walls);

    forAll(fluid.U(), i)
    {
        const point& p = fluid.positions()[i];
        fluid.U()[i] = vector(3*p.z(), -2*p.x(), 0.5*std::sin(400*p.y()));
    }
    fluid.updateRates();

    const scalar r = fluid.kernel().support();
    for (label step = 0; step < 12; ++step)
    {
        const pointField& x = fluid.positions();
        label brute = 0;
        forAll(x, i)
        {
            brute += bruteNeighbours(x, x[i], r, i).size();
        }
        EXPECT_NEAR(fluid.meanNeighbours(), scalar(brute)/x.size(), 1e-12)
            << "step " << step;

        sphTest::step(*runTime, *walls, fluid);
    }
}


TEST(sphCloud, stencilMatchesBruteForceAfterRemovals)
{
    // No floor below a domain that ends at the block's lowest layer: the
    // removals move the lower corner of the particles, and with it the
    // cells of the next grid, which storage must follow
    const fileName dir
    (
        sphTest::makeCase
        (
            sphTest::fluidDict
            (
                "cubicSpline",
                "domain { min (-1 -1 -0.001); max (1 1 1); }",
                "min (0 0 0); max (0.08 0.06 0.05);"
            ),
            vector(0, 0, -9.81),
            1e-3
        )
    );
    autoPtr<Time> runTime(sphTest::makeTime(dir));
    autoPtr<wallList> walls(sphTest::makeWalls(*runTime, ""));
    sphCloud fluid(*runTime, *walls);
    const label n0 = fluid.size();

    const scalar r = fluid.kernel().support();
    for (label step = 0; step < 60; ++step)
    {
        sphTest::step(*runTime, *walls, fluid);

        const pointField& x = fluid.positions();
        label brute = 0;
        forAll(x, i)
        {
            brute += bruteNeighbours(x, x[i], r, i).size();
        }
        EXPECT_NEAR(fluid.meanNeighbours(), scalar(brute)/x.size(), 1e-12)
            << "step " << step << ", " << fluid.nRemoved() << " removed";
    }
    EXPECT_GT(fluid.nRemoved(), 0);
    EXPECT_LT(fluid.size(), n0);
}


// ************************************************************************* //
