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
    Kernel invariants (after SPlisHSPlasH's kernel tests): normalisation
    sum_b W_ab V_b = 1 and sum_b grad W_ab V_b = 0 on a lattice, W >= 0,
    zero beyond the support, gradient antisymmetry and consistency with
    dW/dr, the branch-free pair-loop path against the virtual functions,
    and the run-time selection (an unknown kernel lists the valid ones).
    Also the Tait equation of state.

\*---------------------------------------------------------------------------*/

#include <gtest/gtest.h>

#include "sphKernel.H"
#include "cubicSpline.H"
#include "wendlandC2.H"
#include "sphPairTerms.H"
#include "sphKernelQuotient.H"
#include "taitEquationOfState.H"
#include "IStringStream.H"
#include "mathematicalConstants.H"
#include "Random.H"
#include <limits>

using namespace Foam;

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace
{

dictionary makeDict(const std::string& s)
{
    IStringStream is(s);
    return dictionary(is);
}

const char* kernelNames[] = {"cubicSpline", "wendlandC2"};


//- Sums over a cubic lattice of spacing dx around a point offset from a
//  lattice node: sum W V and sum gradW V
void latticeSums
(
    const sphKernel& k,
    const scalar dx,
    const vector& offset,
    scalar& sumW,
    vector& sumGrad
)
{
    const label nMax = label(std::ceil(k.support()/dx)) + 1;
    const scalar V = dx*dx*dx;
    sumW = 0;
    sumGrad = Zero;
    for (label i = -nMax; i <= nMax; ++i)
    {
        for (label j = -nMax; j <= nMax; ++j)
        {
            for (label l = -nMax; l <= nMax; ++l)
            {
                const vector rab(offset - dx*vector(i, j, l));
                sumW += k.W(mag(rab))*V;
                sumGrad += k.gradW(rab)*V;
            }
        }
    }
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

TEST(sphKernel, normalisationOnLattice)
{
    for (const char* name : kernelNames)
    {
        SCOPED_TRACE(name);
        const scalar dx = 0.01;

        // The paper's h/dx = 1.3: a lattice sum is within a few per mille
        {
            autoPtr<sphKernel> k
            (
                sphKernel::New(makeDict(std::string("kernel ") + name + ";"),
                1.3*dx)
            );
            scalar sumW;
            vector sumGrad;
            latticeSums(*k, dx, Zero, sumW, sumGrad);
            EXPECT_NEAR(sumW, 1, 0.02);
            EXPECT_LT(mag(sumGrad)*k->h(), 1e-12);
        }

        // Well resolved (h/dx = 4), also off-node: the integral is 1
        {
            autoPtr<sphKernel> k
            (
                sphKernel::New(makeDict(std::string("kernel ") + name + ";"),
                4*dx)
            );
            scalar sumW;
            vector sumGrad;
            latticeSums(*k, dx, dx*vector(0.31, 0.17, 0.42), sumW, sumGrad);
            EXPECT_NEAR(sumW, 1, 1e-4);
            EXPECT_LT(mag(sumGrad)*k->h(), 1e-4);
        }
    }
}


TEST(sphKernel, shapeAndGradient)
{
    for (const char* name : kernelNames)
    {
        SCOPED_TRACE(name);
        const scalar h = 0.013;
        autoPtr<sphKernel> k
        (
            sphKernel::New(makeDict(std::string("kernel ") + name + ";"), h)
        );
        EXPECT_EQ(k->type(), word(name));
        EXPECT_DOUBLE_EQ(k->support(), 2*h);

        // Values: non-negative, decreasing, zero at and beyond the support
        scalar wPrev = k->W(0);
        EXPECT_GT(wPrev, 0);
        for (label i = 1; i <= 200; ++i)
        {
            const scalar r = 2*h*i/200;
            const scalar w = k->W(r);
            EXPECT_GE(w, 0);
            EXPECT_LE(w, wPrev + 1e-12*k->W(0));
            wPrev = w;

            // dW/dr against a central difference, F = dWdr/r
            const scalar e = 1e-6*h;
            if (r + e < 2*h)
            {
                const scalar fd = (k->W(r + e) - k->W(r - e))/(2*e);
                EXPECT_NEAR(k->dWdr(r), fd, 1e-5*k->W(0)/h);
                EXPECT_NEAR(k->F(r)*r, k->dWdr(r), 1e-10*k->W(0)/h);
            }
        }
        EXPECT_NEAR(k->W(2*h), 0, 1e-12*k->W(0));
        EXPECT_EQ(k->W(3*h), 0);
        EXPECT_EQ(k->F(2.5*h), 0);
        EXPECT_TRUE(std::isfinite(k->F(0)));

        // Antisymmetry: grad_a W_ab = -grad_b W_ba
        const vector rab(0.3*h, -0.7*h, 0.55*h);
        const vector ga(k->gradW(rab));
        const vector gb(k->gradW(-rab));
        EXPECT_LT(mag(ga + gb), 1e-14*mag(ga));
        EXPECT_LT((ga & rab), 0);     // points from b to a, W decreasing
    }
}


TEST(sphKernel, fastPathMatchesVirtual)
{
    const scalar h = 0.02;
    const dictionary dc(makeDict("kernel cubicSpline;"));
    const dictionary dw(makeDict("kernel wendlandC2;"));
    const sphKernels::cubicSpline cs(dc, h);
    const sphKernels::wendlandC2 wc(dw, h);
    const sphKernel& base = cs;

    for (label i = 0; i <= 300; ++i)
    {
        const scalar r = 2.5*h*i/300;
        scalar w, f, wb, fb;

        cs.evaluate(r*r, w, f);
        base.sphKernel::evaluate(r*r, wb, fb);
        EXPECT_NEAR(w, cs.W(r), 1e-12*cs.W(0));
        EXPECT_NEAR(f, cs.F(r), 1e-10*std::abs(cs.F(h)));
        EXPECT_NEAR(wb, w, 1e-12*cs.W(0));

        wc.evaluate(r*r, w, f);
        EXPECT_NEAR(w, wc.W(r), 1e-12*wc.W(0));
        EXPECT_NEAR(f, wc.F(r), 1e-10*std::abs(wc.F(h)));

        // The pair loops' form: F as a quotient with a positive divisor
        scalar fNum, fDen;
        sphKernels::evaluateQuotient(cs, r*r, w, fNum, fDen);
        EXPECT_GT(fDen, 0);
        EXPECT_LE(fDen, r + 1e-12*h);
        EXPECT_NEAR(w, cs.W(r), 1e-12*cs.W(0));
        EXPECT_NEAR(fNum/fDen, cs.F(r), 1e-10*std::abs(cs.F(h)));
        sphKernels::evaluateQuotient(wc, r*r, w, fNum, fDen);
        EXPECT_EQ(fDen, 1);
        EXPECT_NEAR(w, wc.W(r), 1e-12*wc.W(0));
        EXPECT_NEAR(fNum/fDen, wc.F(r), 1e-10*std::abs(wc.F(h)));
        sphKernels::evaluateQuotient(base, r*r, wb, fNum, fDen);
        EXPECT_EQ(fDen, 1);
        EXPECT_NEAR(fNum/fDen, cs.F(r), 1e-10*std::abs(cs.F(h)));
    }

    // The self pair: no force, finite
    scalar w, f;
    cs.evaluate(0, w, f);
    EXPECT_EQ(f, 0);
    EXPECT_DOUBLE_EQ(w, cs.W(0));
}


TEST(sphPairTerms, sharedReciprocalsMatchTheirDivisions)
{
    // Over the pair loops' ranges (a kernel divisor from 1e-14 m, a
    // density sum near 2000 kg/m3, r^2 + delta^2 from 1e-8 m2) and beyond:
    // each reciprocal within 4 ulp of its own division
    Random rnd(1234);
    const scalar tol = 4*std::numeric_limits<scalar>::epsilon();
    for (label i = 0; i < 10000; ++i)
    {
        const scalar a = std::pow(10, -14 + 14*rnd.sample01<scalar>());
        const scalar b = 1e3 + 2e3*rnd.sample01<scalar>();
        const scalar c = std::pow(10, -8 + 8*rnd.sample01<scalar>());

        scalar ia, ib, ic;
        sphPairTerms::reciprocals(a, b, c, ia, ib, ic);
        EXPECT_NEAR(ia*a, 1, tol) << a << " " << b << " " << c;
        EXPECT_NEAR(ib*b, 1, tol);
        EXPECT_NEAR(ic*c, 1, tol);

        sphPairTerms::reciprocals(a, c, ia, ic);
        EXPECT_NEAR(ia*a, 1, tol);
        EXPECT_NEAR(ic*c, 1, tol);
    }
}


TEST(sphKernel, cubicSplinePairingCorrection)
{
    // Thomas & Couchman: dW/dr held at its extreme, dW/dr(2h/3) =
    // -alpha_D/h, below q = 2/3; W and the gradient beyond unchanged
    const scalar h = 0.01;
    const sphKernels::cubicSpline plain(makeDict("kernel cubicSpline;"), h);
    const sphKernels::cubicSpline tc
    (
        makeDict("kernel cubicSpline; pairingCorrection yes;"), h
    );
    EXPECT_FALSE(plain.pairingCorrection());
    EXPECT_TRUE(tc.pairingCorrection());

    const scalar alpha = 1/(constant::mathematical::pi*h*h*h);
    EXPECT_NEAR(plain.dWdr(2*h/3), -alpha/h, 1e-12*alpha/h);

    for (label i = 1; i <= 300; ++i)
    {
        const scalar r = 2.2*h*i/300;
        EXPECT_DOUBLE_EQ(tc.W(r), plain.W(r));
        const scalar expect = r < 2*h/3 ? -alpha/h : plain.dWdr(r);
        EXPECT_NEAR(tc.dWdr(r), expect, 1e-12*alpha/h) << "r/h " << r/h;
        scalar w, f;
        tc.evaluate(r*r, w, f);
        EXPECT_NEAR(f*r, expect, 1e-10*alpha/h);
        EXPECT_NEAR(tc.F(r)*r, expect, 1e-10*alpha/h);
    }

    // Close particles keep their repulsion (the plain spline loses it)
    EXPECT_NEAR(tc.dWdr(0.05*h), -alpha/h, 1e-12*alpha/h);
    EXPECT_GT(plain.dWdr(0.05*h), -0.2*alpha/h);
}


TEST(sphKernel, paperCubicSplineValues)
{
    // alpha_D = 1/(pi h^3); W(0) = alpha_D, W(h) = alpha_D/4
    const scalar h = 0.01;
    const sphKernels::cubicSpline k(makeDict("kernel cubicSpline;"), h);
    const scalar alpha = 1/(constant::mathematical::pi*h*h*h);
    EXPECT_NEAR(k.W(0), alpha, 1e-12*alpha);
    EXPECT_NEAR(k.W(h), 0.25*alpha, 1e-12*alpha);
    EXPECT_NEAR(k.W(0.5*h), alpha*(1 - 1.5*0.25 + 0.75*0.125), 1e-12*alpha);
    EXPECT_NEAR(k.W(1.5*h), alpha*0.25*0.125, 1e-12*alpha);
}


TEST(sphKernel, unknownKernelListsValidOnes)
{
    FatalIOError.throwExceptions();
    bool caught = false;
    try
    {
        sphKernel::New(makeDict("kernel quinticSplineX;"), 0.01);
    }
    catch (const Foam::IOerror& err)
    {
        caught = true;
        const std::string msg(err.message());
        EXPECT_NE(msg.find("quinticSplineX"), std::string::npos) << msg;
        EXPECT_NE(msg.find("cubicSpline"), std::string::npos) << msg;
        EXPECT_NE(msg.find("wendlandC2"), std::string::npos) << msg;
    }
    FatalIOError.dontThrowExceptions();
    EXPECT_TRUE(caught);
}


TEST(taitEquationOfState, gammaOneIsLinear)
{
    const taitEquationOfState eos(makeDict("rho0 1000; maxVelocity 4;"));
    EXPECT_DOUBLE_EQ(eos.c(), 40);          // c = 10 u_max
    EXPECT_DOUBLE_EQ(eos.gamma(), 1);       // the paper's default
    EXPECT_DOUBLE_EQ(eos.p(1000, 1), 0);
    EXPECT_NEAR(eos.p(1010, 1), 40*40*10, 1e-9);
    EXPECT_NEAR(eos.p(990, 1), -40*40*10, 1e-9);

    // Superficial density: rhoBar = eps rho_f
    EXPECT_NEAR(eos.p(0.6*1000, 0.6), 0, 1e-9);
    EXPECT_NEAR(eos.p(0.6*1010, 0.6), 40*40*10, 1e-6);
    EXPECT_NEAR(eos.rho(eos.p(612.3, 0.6), 0.6), 612.3, 1e-9);
}


TEST(taitEquationOfState, gammaSeven)
{
    const taitEquationOfState eos(makeDict("rho0 1000; c 20; gamma 7;"));
    const scalar B = 1000*20*20/7.0;
    EXPECT_NEAR(eos.p(1010, 1), B*(std::pow(1.01, 7) - 1), 1e-9*B);
    EXPECT_NEAR(eos.rho(eos.p(1023.4, 0.9), 0.9), 1023.4, 1e-9);
    EXPECT_DOUBLE_EQ(eos.maxVelocity(), 2);
}


TEST(taitEquationOfState, needsSpeedOfSound)
{
    FatalIOError.throwExceptions();
    EXPECT_THROW(taitEquationOfState(makeDict("rho0 1000;")), Foam::IOerror);
    EXPECT_THROW
    (
        taitEquationOfState(makeDict("rho0 1000; c 10; gamma 0.5;")),
        Foam::IOerror
    );
    FatalIOError.dontThrowExceptions();
}


// ************************************************************************* //
