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
    The XSPH drift, u_a + eps_XSPH sum_b m_b/rhoHat_ab (u_b - u_a) W_ab:
    the paper's sum where its weight S_a = sum_b m_b/rhoHat_ab W_ab is
    below 1 (the bulk), and bounded by S_a where the particles crowd, so
    that the particle's own velocity keeps the weight 1 - eps_XSPH.  The
    crowded case is a bed of grains (eps = 0.4) through which the fluid
    particles have not been displaced: rhoBar = eps rho, m unchanged, so
    S_a = 0.855/eps = 2.1, and the unbounded drift would run against the
    particle's velocity (1 - 0.5 S_a < 0): the drum's blow-up at 3.09 s.

\*---------------------------------------------------------------------------*/

#include <gtest/gtest.h>

#include "sphTestCase.H"
#include "mathematicalConstants.H"
#include "Random.H"

using namespace Foam;

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace
{

//- Drift of the particle nearest the centre of a 0.1 m lattice (dx 0.01,
//  h 0.013, XSPH 0.5) moving at (1 0 0) among particles at rest, with
//  every particle at fluid fraction eps and rhoBar = eps rho0; also the
//  weight S_a of that particle, summed here from the cubic spline
vector centreDrift(const scalar eps, scalar& S)
{
    using constant::mathematical::pi;

    const fileName dir
    (
        sphTest::makeCase
        (
            sphTest::fluidDict
            (
                "cubicSpline",
                "xsph 0.5;",
                "min (0 0 0); max (0.1 0.1 0.1);"
            )
        )
    );
    autoPtr<Time> runTime(sphTest::makeTime(dir));
    autoPtr<wallList> walls(sphTest::makeWalls(*runTime, ""));
    sphCloud fluid(*runTime, *walls);

    const point centre(0.05, 0.05, 0.05);
    label a = 0;
    forAll(fluid.positions(), i)
    {
        if
        (
            mag(fluid.positions()[i] - centre)
          < mag(fluid.positions()[a] - centre)
        )
        {
            a = i;
        }
        fluid.eps()[i] = eps;
        fluid.rho()[i] = eps*fluid.rho0();
        fluid.U()[i] = Zero;
    }
    fluid.U()[a] = vector(1, 0, 0);
    fluid.updateRates();

    // S_a = sum_b m_b/rhoBar_b W_ab, the cubic spline of the paper
    const scalar h = fluid.h();
    S = 0;
    forAll(fluid.positions(), b)
    {
        const scalar q = mag(fluid.positions()[b] - fluid.positions()[a])/h;
        if (b != a && q < 2)
        {
            const scalar t = 2 - q;
            const scalar s = max(1 - q, scalar(0));
            const scalar W = (t*t*t/4 - s*s*s)/(pi*h*h*h);
            S += fluid.mass()[b]/fluid.rho()[b]*W;
        }
    }

    return fluid.U()[a] + fluid.xsphCorrection()[a];
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

TEST(xsph, bulkIsThePapersSum)
{
    // Among particles at rest the paper's drift is (1 - eps_XSPH S_a) u_a
    scalar S = 0;
    const vector drift(centreDrift(1, S));
    Info<< "lattice: S_a " << S << ", drift " << drift << endl;
    EXPECT_NEAR(S, 0.855, 0.005);
    EXPECT_NEAR(drift.x(), 1 - 0.5*S, 1e-12);
    EXPECT_NEAR(mag(drift - vector(drift.x(), 0, 0)), 0, 1e-12);
}


TEST(xsph, crowdedParticlesKeepTheirOwnVelocity)
{
    // A bed of eps = 0.4 that has not displaced the fluid particles
    scalar S = 0;
    const vector drift(centreDrift(0.4, S));
    Info<< "bed of eps 0.4: S_a " << S << ", drift " << drift
        << ", unbounded it would be " << 1 - 0.5*S << endl;
    EXPECT_NEAR(S, 0.855/0.4, 0.02);
    EXPECT_LT(1 - 0.5*S, 0);            // the paper's sum would reverse it
    EXPECT_NEAR(drift.x(), 0.5, 1e-12);   // (1 - eps_XSPH) u_a
    EXPECT_NEAR(mag(drift - vector(drift.x(), 0, 0)), 0, 1e-12);
}


namespace
{

//- A free cube of 1000 particles (0.1 m, dx 0.01, no gravity) with a
//  seeded random velocity field of 0.1 m/s
autoPtr<sphCloud> randomCube
(
    const std::string& extra,
    autoPtr<Time>& runTime,
    autoPtr<wallList>& walls
)
{
    const fileName dir
    (
        sphTest::makeCase
        (
            sphTest::fluidDict
            (
                "cubicSpline",
                extra,
                "min (0 0 0); max (0.1 0.1 0.1);"
            )
        )
    );
    runTime = sphTest::makeTime(dir);
    walls = sphTest::makeWalls(*runTime, "");
    autoPtr<sphCloud> fluid(new sphCloud(*runTime, *walls));
    Random rnd(7);
    forAll(fluid->U(), i)
    {
        fluid->U()[i] = 0.1*(2*rnd.sample01<vector>() - vector::one);
    }
    fluid->updateRates();
    return fluid;
}


//- rho_a - sum_b m_b W_ab (self included), by particle id: the density a
//  particle carries minus the one its neighbours' positions give
scalarField densityOffset(const sphCloud& fluid)
{
    using constant::mathematical::pi;

    const scalar h = fluid.h();
    const pointField& x = fluid.positions();
    scalarField offset(fluid.size());
    forAll(x, a)
    {
        scalar S = 0;
        forAll(x, b)
        {
            const scalar q = mag(x[b] - x[a])/h;
            const scalar t = max(2 - q, scalar(0));
            const scalar s = max(1 - q, scalar(0));
            S += fluid.mass()[b]*(t*t*t/4 - s*s*s)/(pi*h*h*h);
        }
        offset[fluid.ids()[a]] = fluid.rho()[a] - S;
    }
    return offset;
}

} // End anonymous namespace


TEST(xsph, continuityWithTheDrift)
{
    // xsphContinuity: D rhoBar_a/Dt = sum_b m_b (v_a - v_b) . grad W with
    // the drift v = u + xsph of the particles' motion, i.e. the rate of a
    // cloud whose velocities are u + xsph, without the option
    autoPtr<Time> tA, tB;
    autoPtr<wallList> wA, wB;
    autoPtr<sphCloud> A(randomCube("xsph 0.5; xsphContinuity true;", tA, wA));
    // The drift of the first evaluation is that of the second
    A->updateRates();
    autoPtr<sphCloud> B(randomCube("xsph 0.5;", tB, wB));
    const scalarField rateU(B->drhodt());
    forAll(B->U(), i)
    {
        B->U()[i] += A->xsphCorrection()[i];
    }
    B->updateRates();

    const scalar scale = max(mag(B->drhodt()));
    EXPECT_GT(scale, 1);      // kg/m3/s: the field compresses
    EXPECT_LT(max(mag(A->drhodt() - B->drhodt())), 1e-12*scale);
    // and the drift matters: u alone gives another rate
    EXPECT_GT(max(mag(rateU - B->drhodt())), 0.1*scale);
}


TEST(xsph, continuityWithTheDriftKeepsTheDensityWithThePositions)
{
    // Without a diffusion the continuity density differs from the sum
    // m W of the positions by a constant a particle keeps (the continuity
    // is the time derivative of the sum), as long as the particles move
    // with the velocity of the continuity.  With XSPH they drift with
    // u + xsph: the paper's continuity (with u) lets the two part, and a
    // particle pressed closer by its drift does not feel it (the drum's
    // pool held 1.5 times its volume of water after 14 s:
    // doc/drumSeparator/validation.md, "Water that packs").
    const label nSteps = 100;
    scalar change[2];
    for (label k = 0; k < 2; ++k)
    {
        autoPtr<Time> runTime;
        autoPtr<wallList> walls;
        autoPtr<sphCloud> fluid
        (
            randomCube
            (
                k ? "xsph 0.5; xsphContinuity true;" : "xsph 0.5;",
                runTime,
                walls
            )
        );
        const scalarField off0(densityOffset(*fluid));
        for (label s = 0; s < nSteps; ++s)
        {
            sphTest::step(*runTime, *walls, *fluid);
        }
        const scalarField d(densityOffset(*fluid) - off0);
        change[k] = std::sqrt(sum(sqr(d))/d.size());
    }
    Info<< "rms change of rho - sum m W in " << nSteps << " steps: "
        << change[0] << " (continuity with u), " << change[1]
        << " (with u + xsph) kg/m3" << endl;
    EXPECT_GT(change[0], 0.01);
    EXPECT_LT(change[1], 0.1*change[0]);
}


// ************************************************************************* //
