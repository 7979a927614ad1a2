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
    densityRelaxation adds w_a (rhoSum_a - rho_a)/tau to the continuity,
    rhoSum_a = sum_b m_b W_ab/(sum W dx^3 of the lattice), with the weight
    w_a = max(0, 1 - o_a/oMax) from the centroid offset
    o_a = |sum_b m_b (r_b - r_a) W_ab|/(h sum_b m_b W_ab), times a ramp in
    eps (minFluidFraction to 1) and one in the particle's number of
    neighbours (sum_b m_b W_ab dx^3/(m_a sum W dx^3) from 0.3 to 0.5: an
    isolated particle has 0.145).
    A free cube of water on its lattice, at rest and without gravity, with
    a density the spacing does not give: the rate of every particle is
    checked against a brute-force evaluation of that formula, the bulk
    against the exact (rho0 - rho)/tau, and the faces, where the kernel
    is cut, get none.

\*---------------------------------------------------------------------------*/

#include <gtest/gtest.h>

#include "sphTestCase.H"

using namespace Foam;

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace
{

const scalar cubeL = 0.2;
const scalar tau = 0.2;

//- A cube at rest (dx = 0.01, 8000 particles) with relaxation; its
//  density rho0 (1 + excess), its rates evaluated
struct relaxedCube
{
    fileName dir;
    autoPtr<Time> runTime;
    autoPtr<wallList> walls;
    autoPtr<sphCloud> fluid;

    relaxedCube(const scalar excess, const std::string& extra = "")
    :
        dir
        (
            sphTest::makeCase
            (
                sphTest::fluidDict
                (
                    "cubicSpline",
                    "densityRelaxation { timeScale " + std::to_string(tau)
                  + "; " + extra + " }",
                    "min (0 0 0); max (0.2 0.2 0.2);"
                )
            )
        ),
        runTime(sphTest::makeTime(dir)),
        walls(sphTest::makeWalls(*runTime, "")),
        fluid(new sphCloud(*runTime, *walls))
    {
        const scalar rho0 = fluid->rho0();
        forAll(fluid->rho(), i)
        {
            fluid->rho()[i] = rho0*(1 + excess);
        }
        fluid->updateRates();
    }

    //- Distance to the nearest face
    scalar faceDistance(const label i) const
    {
        const point& x = fluid->positions()[i];
        scalar d = GREAT;
        for (direction c = 0; c < 3; ++c)
        {
            d = min(d, min(x[c], cubeL - x[c]));
        }
        return d;
    }
};

} // End anonymous namespace


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

TEST(densityRelaxation, pullsTheBulkTowardsItsSummationDensity)
{
    const scalar excess = 0.01;
    const relaxedCube cube(excess);
    const sphCloud& fluid = *cube.fluid;
    ASSERT_EQ(fluid.size(), 8000);

    const scalar rho0 = fluid.rho0();
    const scalar h = fluid.h();
    const scalar dx = 0.01;
    const sphKernel& kernel = fluid.kernel();
    const scalar support = kernel.support();

    // The lattice sum of the kernel, by hand (0.99726 for the cubic spline
    // at h = 1.3 dx)
    scalar latticeSum = 0;
    for (label a = -3; a <= 3; ++a)
    {
        for (label b = -3; b <= 3; ++b)
        {
            for (label c = -3; c <= 3; ++c)
            {
                latticeSum +=
                    kernel.W(dx*Foam::sqrt(scalar(a*a + b*b + c*c)))
                   *pow3(dx);
            }
        }
    }
    EXPECT_NEAR(latticeSum, 0.99726, 1e-5);

    const scalar scale = excess*rho0/tau;
    scalar maxFormulaError = 0;
    scalar maxBulkError = 0;
    scalar maxFaceRate = 0;
    scalar minSecondLayerWeight = GREAT, maxSecondLayerWeight = 0;
    label nBulk = 0, nFace = 0;

    const pointField& x = fluid.positions();
    forAll(x, i)
    {
        scalar sw = 0;
        vector centroid(Zero);
        forAll(x, j)
        {
            const vector d(x[j] - x[i]);
            if (mag(d) < support)
            {
                const scalar w = fluid.mass()[j]*kernel.W(mag(d));
                sw += w;
                centroid += w*d;
            }
        }
        const scalar offset = mag(centroid)/(h*sw);
        const scalar numberRatio =
            sw*pow3(dx)/(latticeSum*fluid.mass()[i]);
        const scalar weight =
            max(1 - offset/0.1, scalar(0))
           *min(max((numberRatio - 0.3)/0.2, scalar(0)), scalar(1));
        const scalar expected =
            weight*(sw/latticeSum - fluid.rho()[i])/tau;
        const scalar rate = fluid.drhodt()[i];

        maxFormulaError = max(maxFormulaError, mag(rate - expected));

        const scalar d = cube.faceDistance(i);
        if (d > support)
        {
            // Full kernel on the lattice: rhoSum = rho0 exactly
            maxBulkError = max(maxBulkError, mag(rate + scale));
            ++nBulk;
        }
        else if (d < dx)
        {
            // On a face: the kernel is cut (offset 0.24)
            maxFaceRate = max(maxFaceRate, mag(rate));
            ++nFace;
        }
        else if (d < 2*dx && min(x[i].x(), cubeL - x[i].x()) < 2*dx
              && min(x[i].y(), cubeL - x[i].y()) > support
              && min(x[i].z(), cubeL - x[i].z()) > support)
        {
            // One spacing below a face (and away from the others):
            // offset 0.011, sum short by 0.7 %
            minSecondLayerWeight = min(minSecondLayerWeight, 1 - offset/0.1);
            maxSecondLayerWeight = max(maxSecondLayerWeight, 1 - offset/0.1);
        }
    }

    Info<< "densityRelaxation, cube at rho0 (1 + " << excess << "): rate"
        << " against the formula " << maxFormulaError/scale
        << ", bulk against -(rho - rho0)/tau " << maxBulkError/scale
        << " (" << nBulk << " particles), at the faces " << maxFaceRate/scale
        << " (" << nFace << "), weight one spacing in "
        << minSecondLayerWeight << "-" << maxSecondLayerWeight
        << " (per excess rho0/tau)" << endl;

    EXPECT_GT(nBulk, 500);
    EXPECT_GT(nFace, 1000);
    EXPECT_LT(maxFormulaError, 1e-9*scale);
    EXPECT_LT(maxBulkError, 1e-9*scale);
    EXPECT_EQ(maxFaceRate, 0);
    EXPECT_GT(minSecondLayerWeight, 0.85);
    EXPECT_LT(maxSecondLayerWeight, 0.95);
}


TEST(densityRelaxation, leavesABulkAtItsSpacingAlone)
{
    // rho = rho0 on the lattice: the bulk gets nothing, whatever tau
    const relaxedCube cube(0);
    const sphCloud& fluid = *cube.fluid;
    const scalar support = fluid.kernel().support();

    scalar maxBulkRate = 0;
    forAll(fluid.drhodt(), i)
    {
        if (cube.faceDistance(i) > support)
        {
            maxBulkRate = max(maxBulkRate, mag(fluid.drhodt()[i]));
        }
    }
    Info<< "densityRelaxation, cube at rho0: largest bulk rate "
        << maxBulkRate << " kg/m3/s" << endl;
    EXPECT_LT(maxBulkRate, 1e-9*fluid.rho0()/tau);
}


TEST(densityRelaxation, staysOutOfBedsOfGrains)
{
    // minFluidFraction 0.95: eps = 0.96 halves the rate, eps = 0.9 stops it
    relaxedCube cube(0.01);
    sphCloud& fluid = *cube.fluid;
    const scalar support = fluid.kernel().support();

    label iBulk = -1;
    forAll(fluid.drhodt(), i)
    {
        if (cube.faceDistance(i) > support)
        {
            iBulk = i;
            break;
        }
    }
    ASSERT_GE(iBulk, 0);
    const scalar full = fluid.drhodt()[iBulk];
    EXPECT_LT(full, 0);

    // Uniform eps with rhoBar scaled with it (the fluid's density stays)
    auto rateAt = [&](const scalar e)
    {
        forAll(fluid.eps(), i)
        {
            fluid.eps()[i] = e;
            fluid.rho()[i] = e*fluid.rho0()*1.01;
        }
        fluid.updateRates();
        return fluid.drhodt()[iBulk];
    };
    const scalar half = rateAt(0.975);
    const scalar none = rateAt(0.9);
    Info<< "densityRelaxation: bulk rate " << full << " (eps 1), " << half
        << " (eps 0.975), " << none << " (eps 0.9)" << endl;

    // At eps 0.975, rho = 0.98475 rho0 against rhoSum = rho0: the weight
    // 0.5 of the ramp 0.95-1 on a rate of +0.01525 rho0/tau
    EXPECT_NEAR(half, 0.5*(1 - 0.975*1.01)*fluid.rho0()/tau, 1e-6*mag(full));
    EXPECT_EQ(none, 0);
}


// ************************************************************************* //
