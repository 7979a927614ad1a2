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
    Share of the kernel beyond a wall: its limits, and its values against
    a volume sum of the kernel on a fine lattice.

\*---------------------------------------------------------------------------*/

#include <gtest/gtest.h>

#include "kernelCutFraction.H"
#include "testKernel.H"

using namespace Foam;

TEST(kernelCutFraction, halfAtTheWallNoneBeyondTheSupport)
{
    const scalar h = 0.004;
    testCubicSpline kernel(h);
    const kernelCutFraction gamma(kernel);

    EXPECT_EQ(gamma.support(), 2*h);
    EXPECT_NEAR(gamma(0), 0.5, 1e-15);
    EXPECT_NEAR(gamma(-h), 0.5, 1e-15);
    EXPECT_EQ(gamma(2*h), 0);
    EXPECT_EQ(gamma(3*h), 0);
    EXPECT_LT(gamma(1.999*h), 1e-9);

    // Decreasing from the wall to the edge of the support
    scalar last = gamma(0);
    for (label k = 1; k <= 400; ++k)
    {
        const scalar g = gamma(k*2*h/400);
        EXPECT_LT(g, last) << "d = " << k*2*h/400;
        last = g;
    }

    // No kernel: nothing beyond any wall
    const kernelCutFraction none;
    EXPECT_EQ(none(0), 0);
}


TEST(kernelCutFraction, matchesAVolumeSumOfTheKernel)
{
    // Midpoint sums of W over cells of h/n with cell faces on the plane
    // z = d, as shares of the sum over all cells (which cancels the
    // lattice's error in the normalisation).  Measured error of these
    // sums at n = 30: below 2e-5 (the kernel is C2, the error O(1/n^2)).
    const scalar h = 0.004;
    testCubicSpline kernel(h);
    const kernelCutFraction gamma(kernel);

    const label n = 30;
    const scalar dx = h/n;
    const label m = 2*n;            // cells per support radius

    for (const scalar dOverH : {0.0, 0.25, 0.8, 1.3, 1.8})
    {
        const scalar d = dOverH*h;
        // z cells from d - (m + k) dx: faces at z = d
        const label below = label((d + 2*h)/dx) + 1;
        scalar all = 0, beyond = 0;
        for (label k = -below; k < m; ++k)
        {
            const scalar z = d + (k + 0.5)*dx;
            for (label j = -m; j < m; ++j)
            {
                const scalar y = (j + 0.5)*dx;
                for (label i = -m; i < m; ++i)
                {
                    const scalar x = (i + 0.5)*dx;
                    const scalar W = kernel.W(Foam::sqrt(x*x + y*y + z*z));
                    all += W;
                    if (z > d)
                    {
                        beyond += W;
                    }
                }
            }
        }
        EXPECT_NEAR(gamma(d), beyond/all, 1e-4) << "d/h = " << dOverH;
    }
}


TEST(kernelCutFraction, distanceInvertsTheShare)
{
    const scalar h = 0.004;
    testCubicSpline kernel(h);
    const kernelCutFraction gamma(kernel);

    for (label k = 0; k <= 190; ++k)
    {
        const scalar d = k*0.01*h;
        EXPECT_NEAR(gamma.distance(gamma(d)), d, 1e-9*h) << "d = " << d;
    }
    EXPECT_EQ(gamma.distance(0.5), 0);
    EXPECT_EQ(gamma.distance(0.7), 0);
    EXPECT_EQ(gamma.distance(0), 2*h);
    EXPECT_EQ(gamma.distance(-1), 2*h);
}


// ************************************************************************* //
