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


// ************************************************************************* //
