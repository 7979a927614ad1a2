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
    Local-averaging exchange on plain arrays: momentum balance, fluid
    fraction of a lattice of grains, Shepard interpolation, dry grains,
    the floor, thread-count independence.

\*---------------------------------------------------------------------------*/

#include <gtest/gtest.h>

#include "localAveraging.H"
#include "shepardRamp.H"
#include "submergedFraction.H"
#include "diFelice.H"
#include "testKernel.H"
#include "kernelCutFraction.H"
#include "Random.H"
#include "IStringStream.H"
#include "mathematicalConstants.H"

#ifdef _OPENMP
    #include <omp.h>
#endif

using namespace Foam;

namespace
{

dictionary dragDict(const word& type)
{
    IStringStream is("dragModel " + type + ";");
    return dictionary(is);
}

const scalar pi = constant::mathematical::pi;

//- Fluid on a simple cubic lattice of spacing dx filling [0, L]^3
struct fluidLattice
{
    pointField x;
    scalarField V;
    vectorField U;
    scalarField eps;
    vectorField f;

    fluidLattice(const scalar dx, const vector& L)
    {
        DynamicList<point> pts;
        for (scalar z = 0.5*dx; z < L.z(); z += dx)
        {
            for (scalar y = 0.5*dx; y < L.y(); y += dx)
            {
                for (scalar x = 0.5*dx; x < L.x(); x += dx)
                {
                    pts.append(point(x, y, z));
                }
            }
        }
        x.transfer(pts);
        V.setSize(x.size(), dx*dx*dx);
        U.setSize(x.size(), Zero);
        eps.setSize(x.size(), 1);
        f.setSize(x.size(), Zero);
    }
};

//- Random grains in a box
struct grainSet
{
    pointField x;
    scalarField d;
    vectorField U;
    vectorField F;

    grainSet(const label n, const boundBox& bb, const scalar d0, Random& rnd)
    :
        x(n),
        d(n),
        U(n),
        F(n, Zero)
    {
        forAll(x, i)
        {
            x[i] = bb.min() + cmptMultiply(rnd.sample01<vector>(), bb.span());
            d[i] = d0*(0.8 + 0.4*rnd.sample01<scalar>());
            U[i] = 0.2*(rnd.sample01<vector>() - 0.5*vector::one);
        }
    }
};

}


TEST(localAveraging, exchangedMomentumSumsToZero)
{
    dragModels::diFelice drag(dragDict("diFelice"));
    const wetnessModels::shepardRamp ramp;
    grainFluidForce force(drag, 1000, 1e-6, vector(0, -9.81, 0), ramp);

    const scalar h = 0.0054;

    testCubicSpline kernel(h);
    Random rnd(1234);

    for (label trial = 0; trial < 5; ++trial)
    {
        // Disordered fluid with a free surface (the box is only partly
        // filled) and grains inside, at the surface and in the air
        fluidLattice fluid(h/1.3, vector(0.06, 0.05, 0.06));
        forAll(fluid.x, a)
        {
            fluid.x[a] += 0.2*h*(rnd.sample01<vector>() - 0.5*vector::one);
            fluid.U[a] = 0.1*(rnd.sample01<vector>() - 0.5*vector::one);
            fluid.V[a] *= 0.9 + 0.2*rnd.sample01<scalar>();
        }
        grainSet grains
        (
            200 + 100*trial,
            boundBox(point(-0.01, -0.01, -0.01), point(0.07, 0.08, 0.07)),
            0.003,
            rnd
        );

        localAveraging exchange;
        exchange.compute
        (
            kernel, 0.3, force,
            fluid.x, fluid.V, fluid.U,
            grains.x, grains.d, grains.U,
            fluid.eps, fluid.f, grains.F
        );

        const vector sumFluid = sum(fluid.f);
        const vector sumGrains = sum(grains.F);
        const scalar scale = sum(mag(grains.F));

        ASSERT_GT(scale, 0);
        EXPECT_LT(mag(sumFluid + sumGrains), 1e-13*scale)
            << "trial " << trial << " |sum| " << mag(sumFluid + sumGrains)
            << " scale " << scale;

        // Some grains are dry, some wet: both branches are exercised
        label nDry = 0, nWet = 0;
        forAll(grains.x, i)
        {
            if (exchange.wetness()[i] == 0)
            {
                ++nDry;
                EXPECT_EQ(mag(grains.F[i]), 0);
                EXPECT_EQ(exchange.grainEps()[i], 1);
            }
            else if (exchange.wetness()[i] == 1)
            {
                ++nWet;
            }
        }
        EXPECT_GT(nDry, 0);
        EXPECT_GT(nWet, 0);
    }
}


TEST(localAveraging, fluidFractionOfALatticeOfGrains)
{
    dragModels::diFelice drag(dragDict("diFelice"));
    const wetnessModels::shepardRamp ramp;
    grainFluidForce force(drag, 1000, 1e-6, vector::zero, ramp);

    // Grains d = 3 mm on a simple cubic lattice of spacing s = 4 mm:
    // solid fraction pi/6 (d/s)^3 = 0.2209; fluid (h = 5.4 mm) on a
    // finer, offset lattice
    const scalar h = 0.0054, s = 0.004, d = 0.003;
    testCubicSpline kernel(h);
    const scalar L = 0.06;

    fluidLattice fluid(h/1.3, vector(L, L, L));
    fluidLattice grainPts(s, vector(L, L, L));
    scalarField dg(grainPts.x.size(), d);
    vectorField Fg(grainPts.x.size(), Zero);

    localAveraging exchange;
    exchange.compute
    (
        kernel, 0.3, force,
        fluid.x, fluid.V, fluid.U,
        grainPts.x, dg, grainPts.U,
        fluid.eps, fluid.f, Fg
    );

    const scalar epsExact = 1 - pi/6*pow3(d/s);
    label nInner = 0;
    forAll(fluid.x, a)
    {
        const point& p = fluid.x[a];
        if (min(cmptMin(p), L - cmptMax(p)) > 2*h + s)
        {
            ++nInner;
            EXPECT_NEAR(fluid.eps[a], epsExact, 0.01*epsExact);
        }
    }
    EXPECT_GT(nInner, 10);

    // Shepard interpolation of a field that is constant inside: the
    // grains well inside see that eps, fluid at rest, no force
    forAll(grainPts.x, i)
    {
        const point& p = grainPts.x[i];
        if (min(cmptMin(p), L - cmptMax(p)) > 4*h + s)
        {
            EXPECT_NEAR(exchange.grainEps()[i], epsExact, 0.01*epsExact);
            EXPECT_EQ(exchange.wetness()[i], 1);
            EXPECT_LT(mag(Fg[i]), 1e-30);
        }
    }
}


TEST(localAveraging, fluidFractionGradientMatchesFiniteDifferences)
{
    // grad eps_a = -sum_i V_i grad_a W_ai (the fluid's fluidDensity
    // continuity and its drift of eps use it) against central differences
    // of eps_a over the fluid position, floor not reached
    dragModels::diFelice drag(dragDict("diFelice"));
    const wetnessModels::shepardRamp ramp;
    grainFluidForce force(drag, 1000, 1e-6, vector::zero, ramp);
    const scalar h = 0.004, d = 0.003;
    testCubicSpline kernel(h);

    Random rnd(7);
    pointField xg(40);
    forAll(xg, i)
    {
        xg[i] = 0.012*point(rnd.sample01<scalar>(), rnd.sample01<scalar>(),
            rnd.sample01<scalar>());
    }
    const scalarField dg(xg.size(), d);
    const vectorField Ug(xg.size(), Zero);
    vectorField Fg(xg.size(), Zero);

    pointField xf(20);
    forAll(xf, a)
    {
        xf[a] = point(0.002, 0.002, 0.002)
          + 0.008*point(rnd.sample01<scalar>(), rnd.sample01<scalar>(),
                rnd.sample01<scalar>());
    }
    const scalarField Vf(xf.size(), pow3(h/1.3));
    const vectorField Uf(xf.size(), Zero);
    scalarField eps(xf.size());
    vectorField f(xf.size());
    vectorField gradEps(xf.size());

    localAveraging exchange;
    auto epsAt = [&](const pointField& pts)
    {
        exchange.compute
        (
            kernel, 0.01, force, pts, Vf, Uf, xg, dg, Ug, eps, f, Fg
        );
        return scalarField(eps);
    };

    epsAt(xf);
    exchange.fluidFractionGradient(kernel, 0.01, xf, xg, eps, gradEps);
    const vectorField g0(gradEps);

    const scalar delta = 1e-7;
    label nChecked = 0;
    for (direction c = 0; c < 3; ++c)
    {
        pointField xp(xf), xm(xf);
        forAll(xf, a)
        {
            xp[a][c] += delta;
            xm[a][c] -= delta;
        }
        const scalarField ep(epsAt(xp)), em(epsAt(xm));
        forAll(xf, a)
        {
            const scalar fd = (ep[a] - em[a])/(2*delta);
            EXPECT_NEAR(g0[a][c], fd, 1e-5*(1 + mag(g0[a])))
                << "particle " << a << " component " << label(c);
            ++nChecked;
        }
    }
    EXPECT_EQ(nChecked, 60);
    EXPECT_GT(max(mag(g0)), 10.0);
}


TEST(localAveraging, shepardInterpolationIsExactForUniformFields)
{
    dragModels::diFelice drag(dragDict("diFelice"));
    const wetnessModels::shepardRamp ramp;
    grainFluidForce force(drag, 1000, 1e-6, vector::zero, ramp);

    const scalar h = 0.005;

    testCubicSpline kernel(h);
    Random rnd(7);
    fluidLattice fluid(h/1.3, vector(0.05, 0.05, 0.05));
    forAll(fluid.x, a)
    {
        fluid.x[a] += 0.3*h*(rnd.sample01<vector>() - 0.5*vector::one);
        fluid.V[a] *= 0.8 + 0.4*rnd.sample01<scalar>();
    }
    const vector U0(0.1, -0.2, 0.05);
    fluid.U = U0;

    // Tiny grains: eps stays ~1 everywhere
    grainSet grains
    (
        50, boundBox(point(0.01, 0.01, 0.01), point(0.04, 0.04, 0.04)), 1e-5, rnd
    );

    localAveraging exchange;
    exchange.compute
    (
        kernel, 0.3, force,
        fluid.x, fluid.V, fluid.U,
        grains.x, grains.d, grains.U,
        fluid.eps, fluid.f, grains.F
    );

    forAll(grains.x, i)
    {
        EXPECT_LT(mag(exchange.grainFluidVelocity()[i] - U0), 1e-14);
        EXPECT_NEAR(exchange.shepardSum()[i], 1, 0.1);
    }
}


TEST(localAveraging, grainsWithoutFluidExchangeNothing)
{
    dragModels::diFelice drag(dragDict("diFelice"));
    const wetnessModels::shepardRamp ramp;
    grainFluidForce force(drag, 1000, 1e-6, vector(0, 0, -9.81), ramp);

    const scalar h = 0.005;

    testCubicSpline kernel(h);
    fluidLattice fluid(h/1.3, vector(0.03, 0.03, 0.03));
    Random rnd(3);
    // Grains far above the fluid, and no grains at all
    grainSet grains
    (
        20, boundBox(point(0, 0, 0.1), point(0.03, 0.03, 0.13)), 0.003, rnd
    );

    localAveraging exchange;
    exchange.compute
    (
        kernel, 0.3, force,
        fluid.x, fluid.V, fluid.U,
        grains.x, grains.d, grains.U,
        fluid.eps, fluid.f, grains.F
    );
    EXPECT_EQ(exchange.nPairs(), 0);
    EXPECT_EQ(sum(mag(grains.F)), 0);
    EXPECT_EQ(sum(mag(fluid.f)), 0);
    EXPECT_EQ(min(fluid.eps), 1);

    pointField noPoints;
    scalarField noScalars;
    vectorField noVectors;
    exchange.compute
    (
        kernel, 0.3, force,
        fluid.x, fluid.V, fluid.U,
        noPoints, noScalars, noVectors,
        fluid.eps, fluid.f, noVectors
    );
    EXPECT_EQ(min(fluid.eps), 1);
    EXPECT_EQ(sum(mag(fluid.f)), 0);
}


TEST(localAveraging, grainOnAWallUnderWaterGetsItsFullBuoyancy)
{
    // Still water over a floor z = 0 (fluid lattice from dx/2 up), grains
    // of 3 mm on the floor and deep inside.  The floor cuts the kernel of
    // the grain on it: its Shepard sum is about 1/2, and only the open
    // fraction 1 - gamma(z) of its kernel gives it its full buoyancy.
    const vector g(0, 0, -9.81);
    const scalar rhoF = 1000;
    dragModels::diFelice drag(dragDict("diFelice"));
    const wetnessModels::shepardRamp ramp;
    grainFluidForce force(drag, rhoF, 1e-6, g, ramp);

    const scalar h = 0.005, d = 0.003, L = 0.06;
    testCubicSpline kernel(h);
    const kernelCutFraction gamma(kernel);
    fluidLattice fluid(h/1.3, vector(L, L, 0.04));

    pointField xg({point(L/2, L/2, d/2), point(L/2, L/2, 0.02)});
    scalarField dg(2, d);
    vectorField Ug(2, Zero);
    vectorField Fg(2, Zero);
    const scalar B = pi/6*pow3(d)*rhoF*mag(g);

    // Without the floor's cut: the grain on it is half wet
    localAveraging exchange;
    exchange.compute
    (
        kernel, 0.3, force,
        fluid.x, fluid.V, fluid.U,
        xg, dg, Ug,
        fluid.eps, fluid.f, Fg
    );
    const scalar S0 = exchange.shepardSum()[0];
    const scalar Sdeep = exchange.shepardSum()[1];
    EXPECT_LT(S0, 0.75*Sdeep);
    EXPECT_LT(Fg[0].z(), 0.9*B);
    EXPECT_NEAR(Fg[1].z(), B, 1e-12*B);

    // With it: both grains get V rho_f g, and the fluid takes it back
    auto openFraction = [&gamma](const point& x) { return 1 - gamma(x.z()); };
    exchange.compute
    (
        kernel, 0.3, force,
        fluid.x, fluid.V, fluid.U,
        xg, dg, Ug,
        fluid.eps, fluid.f, Fg,
        openFraction
    );
    EXPECT_NEAR(exchange.shepardSum()[0], S0/(1 - gamma(d/2)), 1e-12);
    Info<< "S on the floor " << S0 << ", open fraction " << 1 - gamma(d/2)
        << ", corrected " << exchange.shepardSum()[0] << ", deep " << Sdeep
        << endl;
    // The open part of the kernel is as full as a deep one (to the
    // lattice's own scatter of the Shepard sum, 3 % at h = 1.3 dx)
    EXPECT_NEAR(exchange.shepardSum()[0], Sdeep, 0.03*Sdeep);
    EXPECT_EQ(exchange.shepardSum()[1], Sdeep);
    EXPECT_EQ(exchange.wetness()[0], 1);
    EXPECT_NEAR(Fg[0].z(), B, 1e-12*B);
    EXPECT_NEAR(Fg[1].z(), B, 1e-12*B);
    EXPECT_NEAR(sum(fluid.f).z(), -2*B, 1e-12*B);

    // A grain on the floor with no water over it stays dry
    fluidLattice none(h/1.3, vector(L, L, 0));
    vectorField F1(1, Zero);
    exchange.compute
    (
        kernel, 0.3, force,
        none.x, none.V, none.U,
        pointField(1, xg[0]), scalarField(1, d), vectorField(1, Zero),
        none.eps, none.f, F1,
        openFraction
    );
    EXPECT_EQ(exchange.wetness()[0], 0);
    EXPECT_EQ(mag(F1[0]), 0);
}


TEST(localAveraging, lightGrainFloatsWithItsCentreUnderTheSurface)
{
    // Still water on a lattice up to the plane z = H (top layer dx/2
    // under it).  A PP grain (950 kg/m3, d = 3.5 mm) is in equilibrium
    // where the interaction force carries its weight: with the wetness
    // submergedFraction, where the submerged fraction of the sphere is
    // 0.95, i.e. its centre 0.72 r under the surface, as a sphere floats.
    const vector g(0, 0, -9.81);
    const scalar rhoF = 1000, rhoP = 950;
    dragModels::diFelice drag(dragDict("diFelice"));

    const scalar h = 0.005, dx = h/1.3, d = 0.0035, r = d/2;
    const scalar L = 13*dx, H = 10*dx;
    testCubicSpline kernel(h);
    const kernelCutFraction gamma(kernel);
    const wetnessModels::submergedFraction submerged(gamma);
    grainFluidForce force(drag, rhoF, 1e-6, g, submerged);
    const wetnessModels::shepardRamp shepard;
    grainFluidForce ramp(drag, rhoF, 1e-6, g, shepard);
    fluidLattice fluid(dx, vector(L, L, H));

    // Depth of the centre at which the cap fraction is rhoP/rhoF
    scalar lo = -1, hi = 1;
    for (label k = 0; k < 60; ++k)
    {
        const scalar z = 0.5*(lo + hi);
        (0.25*sqr(1 + z)*(2 - z) < rhoP/rhoF ? lo : hi) = z;
    }
    const scalar zExact = H - 0.5*(lo + hi)*r;
    EXPECT_NEAR(zExact, H - 0.72*r, 0.01*r);

    // Net upward force (interaction force less weight) against height:
    // up below the surface, down in air; bisection for where it vanishes
    const scalar V = pi/6*pow3(d);
    auto floatHeight = [&](const grainFluidForce& f)
    {
        localAveraging exchange;
        pointField xg(1);
        scalarField dg(1, d);
        vectorField Ug(1, Zero), Fg(1, Zero);
        auto net = [&](const scalar z)
        {
            xg[0] = point(L/2, L/2, z);
            exchange.compute
            (
                kernel, 0.3, f,
                fluid.x, fluid.V, fluid.U,
                xg, dg, Ug,
                fluid.eps, fluid.f, Fg
            );
            return Fg[0].z() - rhoP*V*mag(g);
        };
        scalar zLo = H - 3*h, zHi = H + h;
        EXPECT_GT(net(zLo), 0);
        EXPECT_LT(net(zHi), 0);
        for (label k = 0; k < 40; ++k)
        {
            const scalar z = 0.5*(zLo + zHi);
            (net(z) > 0 ? zLo : zHi) = z;
        }
        return 0.5*(zLo + zHi);
    };

    const scalar zFloat = floatHeight(force);
    const scalar zRamp = floatHeight(ramp);
    Info<< "PP floats with its centre at H - " << (H - zFloat)/r
        << " r (exact " << (H - zExact)/r << " r), with the shepardRamp at H - "
        << (H - zRamp)/r << " r" << endl;

    // The lattice's surface is not quite a plane: 0.1 h (= 0.29 r)
    EXPECT_NEAR(zFloat, zExact, 0.1*h);

    // The ramp (0.2, 0.8) floats it deeper, outside that tolerance
    EXPECT_LT(zRamp, zExact - 0.1*h);
}


TEST(localAveraging, fluidFractionFloor)
{
    dragModels::diFelice drag(dragDict("diFelice"));
    const wetnessModels::shepardRamp ramp;
    grainFluidForce force(drag, 1000, 1e-6, vector(0, 0, -9.81), ramp);

    // Grains overlapping far beyond any packing: eps_a = epsMin, and the
    // force stays finite
    const scalar h = 0.005;
    testCubicSpline kernel(h);
    fluidLattice fluid(h/1.3, vector(0.03, 0.03, 0.03));
    Random rnd(5);
    grainSet grains
    (
        3000, boundBox(point(0.01, 0.01, 0.01), point(0.02, 0.02, 0.02)),
        0.003, rnd
    );

    localAveraging exchange;
    exchange.compute
    (
        kernel, 0.3, force,
        fluid.x, fluid.V, fluid.U,
        grains.x, grains.d, grains.U,
        fluid.eps, fluid.f, grains.F
    );

    EXPECT_EQ(min(fluid.eps), 0.3);
    EXPECT_GE(min(exchange.grainEps()), 0.3);
    forAll(grains.F, i)
    {
        EXPECT_TRUE(std::isfinite(mag(grains.F[i])));
    }
    forAll(fluid.f, a)
    {
        EXPECT_TRUE(std::isfinite(mag(fluid.f[a])));
    }
}


TEST(localAveraging, independentOfTheThreadCount)
{
#ifdef _OPENMP
    dragModels::diFelice drag(dragDict("diFelice"));
    const wetnessModels::shepardRamp ramp;
    grainFluidForce force(drag, 1000, 1e-6, vector(0, -9.81, 0), ramp);

    const scalar h = 0.0054;

    testCubicSpline kernel(h);
    Random rnd(99);
    fluidLattice fluid(h/1.3, vector(0.06, 0.05, 0.06));
    forAll(fluid.x, a)
    {
        fluid.x[a] += 0.2*h*(rnd.sample01<vector>() - 0.5*vector::one);
        fluid.U[a] = 0.1*(rnd.sample01<vector>() - 0.5*vector::one);
    }
    grainSet grains
    (
        500, boundBox(point(0, 0, 0), point(0.06, 0.06, 0.06)), 0.003, rnd
    );

    const int nThreads0 = omp_get_max_threads();

    List<scalarField> eps(3);
    List<vectorField> f(3), F(3);
    const int threads[3] = {1, 2, 3};
    for (label run = 0; run < 3; ++run)
    {
        omp_set_num_threads(threads[run]);
        localAveraging exchange;
        exchange.compute
        (
            kernel, 0.3, force,
            fluid.x, fluid.V, fluid.U,
            grains.x, grains.d, grains.U,
            fluid.eps, fluid.f, grains.F
        );
        eps[run] = fluid.eps;
        f[run] = fluid.f;
        F[run] = grains.F;
    }
    omp_set_num_threads(nThreads0);

    for (label run = 1; run < 3; ++run)
    {
        // Bitwise: gathers in a fixed order
        EXPECT_TRUE(eps[run] == eps[0]);
        EXPECT_TRUE(f[run] == f[0]);
        EXPECT_TRUE(F[run] == F[0]);
    }
#else
    GTEST_SKIP() << "built without OpenMP";
#endif
}


TEST(localAveraging, repeatedComputeIsReproducible)
{
    // Storage reused between calls (and shrinking clouds) gives the same
    // results as a fresh object
    dragModels::diFelice drag(dragDict("diFelice"));
    const wetnessModels::shepardRamp ramp;
    grainFluidForce force(drag, 1000, 1e-6, vector(0, -9.81, 0), ramp);

    const scalar h = 0.0054;

    testCubicSpline kernel(h);
    Random rnd(11);
    fluidLattice fluid(h/1.3, vector(0.04, 0.04, 0.04));
    grainSet big
    (
        400, boundBox(point(0, 0, 0), point(0.04, 0.04, 0.04)), 0.003, rnd
    );
    grainSet small
    (
        100, boundBox(point(0, 0, 0), point(0.04, 0.04, 0.04)), 0.003, rnd
    );

    localAveraging reused;
    reused.compute
    (
        kernel, 0.3, force, fluid.x, fluid.V, fluid.U,
        big.x, big.d, big.U, fluid.eps, fluid.f, big.F
    );
    reused.compute
    (
        kernel, 0.3, force, fluid.x, fluid.V, fluid.U,
        small.x, small.d, small.U, fluid.eps, fluid.f, small.F
    );
    const vectorField f1(fluid.f), F1(small.F);

    localAveraging fresh;
    fresh.compute
    (
        kernel, 0.3, force, fluid.x, fluid.V, fluid.U,
        small.x, small.d, small.U, fluid.eps, fluid.f, small.F
    );
    EXPECT_TRUE(fluid.f == f1);
    EXPECT_TRUE(small.F == F1);
}

// ************************************************************************* //
