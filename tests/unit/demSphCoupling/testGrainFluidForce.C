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
    Interaction force on one grain: buoyancy, drag/eps, the wetness laws at
    the free surface (ramp, submerged fraction).

\*---------------------------------------------------------------------------*/

#include <gtest/gtest.h>

#include "grainFluidForce.H"
#include "shepardRamp.H"
#include "submergedFraction.H"
#include "testKernel.H"
#include "diFelice.H"
#include "IStringStream.H"
#include "mathematicalConstants.H"

using namespace Foam;

namespace
{

dictionary dragDict(const word& type)
{
    IStringStream is("dragModel " + type + ";");
    return dictionary(is);
}

const scalar pi = constant::mathematical::pi;

}


TEST(grainFluidForce, buoyancyOfAGrainAtRestInStillFluid)
{
    dragModels::diFelice drag(dragDict("diFelice"));
    const vector g(0, -9.81, 0);
    const wetnessModels::shepardRamp ramp;
    grainFluidForce force(drag, 1000, 1e-6, g, ramp);

    const scalar d = 0.003;
    const vector F = force.F(d, 0.8, vector::zero, 1);
    // -V rho_f g: upwards, Archimedes, whatever eps
    EXPECT_NEAR(F.y(), pi/6*d*d*d*1000*9.81, 1e-15);
    EXPECT_EQ(F.x(), 0);
    EXPECT_EQ(F.z(), 0);
}


TEST(grainFluidForce, dragIsDividedByEps)
{
    dragModels::diFelice drag(dragDict("diFelice"));
    const wetnessModels::shepardRamp ramp;
    grainFluidForce force(drag, 1000, 1e-6, vector::zero, ramp);

    const scalar d = 0.0027, eps = 0.6;
    const vector Ur(0.02, 0, 0);
    const vector F = force.F(d, eps, Ur, 1);
    // 4.24975294965e-06 is F_D by hand (see testDragModels)
    EXPECT_NEAR(F.x()/(4.24975294965e-06/eps), 1, 1e-10);
}


TEST(grainFluidForce, wetnessRamp)
{
    dragModels::diFelice drag(dragDict("diFelice"));
    const wetnessModels::shepardRamp ramp;
    grainFluidForce force(drag, 1000, 1e-6, vector(0, 0, -9.81), ramp);

    EXPECT_EQ(ramp.wetness(0), 0);
    EXPECT_EQ(ramp.wetness(0.2), 0);
    EXPECT_NEAR(ramp.wetness(0.5), 0.5, 1e-15);
    EXPECT_EQ(ramp.wetness(0.8), 1);
    EXPECT_EQ(ramp.wetness(1.05), 1);

    // Half-immersed grain: half of the buoyancy; dry grain: nothing
    const scalar d = 0.004;
    const scalar B = pi/6*d*d*d*1000*9.81;
    EXPECT_NEAR(force.F(d, 1, vector::zero, 0.5).z(), 0.5*B, 1e-15);
    EXPECT_EQ(mag(force.F(d, 1, vector(1, 2, 3), 0)), 0);
}


TEST(grainFluidForce, submergedFractionWetness)
{
    // Cubic spline h = 16 mm, grains d = 3.5 mm: the drum's quick mode
    dragModels::diFelice drag(dragDict("diFelice"));
    const scalar h = 0.016, d = 0.0035, r = d/2;
    testCubicSpline kernel(h);
    const kernelCutFraction gamma(kernel);
    const wetnessModels::submergedFraction submerged(gamma);
    grainFluidForce force(drag, 1000, 1e-6, vector(0, 0, -9.81), submerged);
    ASSERT_TRUE(isA<wetnessModels::submergedFraction>(force.wetnessLaw()));

    // Dry and wet limits: the centre r above and r below a plane surface
    EXPECT_NEAR(force.drySum(d), gamma(r), 1e-15);
    EXPECT_NEAR(force.wetSum(d), 1 - gamma(r), 1e-15);
    EXPECT_GT(force.drySum(d), 0.4);
    EXPECT_LT(force.wetSum(d), 0.6);
    EXPECT_EQ(force.wetness(0, d), 0);
    EXPECT_EQ(force.wetness(force.drySum(d), d), 0);
    EXPECT_EQ(force.wetness(force.wetSum(d), d), 1);
    EXPECT_EQ(force.wetness(1.05, d), 1);

    // Centred on the surface: half; the cap fractions of depths z and -z
    // add up to 1; the centre at depth z = r/2 gives the cap
    // (1 + 1/2)^2 (2 - 1/2)/4 = 27/32
    EXPECT_NEAR(force.wetness(0.5, d), 0.5, 1e-12);
    scalar last = 0;
    for (label k = 1; k < 100; ++k)
    {
        const scalar S = 0.4 + 0.2*k/100;
        const scalar w = force.wetness(S, d);
        EXPECT_NEAR(w + force.wetness(1 - S, d), 1, 1e-9) << "S = " << S;
        EXPECT_GE(w, last);
        last = w;
    }
    EXPECT_NEAR(force.wetness(1 - gamma(r/2), d), 27.0/32, 1e-6);

    // Larger grains have a wider transition
    EXPECT_LT(force.drySum(2*d), force.drySum(d));

    // Which grains a wall's open fraction (>= 1/2) can change
    EXPECT_FALSE(force.needsOpenFraction(0.5*force.drySum(d), d));
    EXPECT_TRUE(force.needsOpenFraction(0.3, d));
    EXPECT_TRUE(force.needsOpenFraction(0.55, d));
    EXPECT_FALSE(force.needsOpenFraction(force.wetSum(d), d));
}


TEST(grainFluidForce, badShepardThresholdsAreFatal)
{
    dragModels::diFelice drag(dragDict("diFelice"));
    FatalError.throwExceptions();
    EXPECT_THROW
    (
        wetnessModels::shepardRamp(0.5, 0.4),
        Foam::error
    );
    FatalError.dontThrowExceptions();
}

// ************************************************************************* //
