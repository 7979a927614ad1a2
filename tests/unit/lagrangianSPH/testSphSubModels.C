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
    The fluid's sub-models on their own: the run-time selection of each
    family (types, <type>Coeffs, unknown types listing the valid ones, bad
    coefficients), the density diffusions' pair terms against the linear
    fields they must leave alone, the two pressure-gradient forms against
    each other and against their formulas, the bounded XSPH as the convex
    bound of the paper's, the summation relaxation's lattice sum and
    weights, and the time-step criteria.

\*---------------------------------------------------------------------------*/

#include <gtest/gtest.h>

#include "densityDiffusion.H"
#include "molteniColagrossi.H"
#include "deltaSPH.H"
#include "noDensityDiffusion.H"
#include "pressureGradient.H"
#include "transportVelocity.H"
#include "summationDensityRelaxation.H"
#include "sphTimeStepControl.H"
#include "sphKernel.H"
#include "IStringStream.H"

using namespace Foam;

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace
{

dictionary dict(const std::string& s)
{
    IStringStream is(s);
    return dictionary(is);
}

//- The message of the FatalIOError that f raises ("" if none)
template<class F>
std::string fatalMessage(F f)
{
    FatalIOError.throwExceptions();
    std::string msg;
    try
    {
        f();
    }
    catch (const Foam::IOerror& err)
    {
        msg = err.message();
        if (msg.empty())
        {
            msg = "(empty message)";
        }
    }
    FatalIOError.dontThrowExceptions();
    return msg;
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

TEST(densityDiffusion, selectsEachTypeWithItsCoefficients)
{
    const auto none = densityDiffusion::New(dict(""));
    EXPECT_EQ(none->type(), "none");
    EXPECT_EQ(none->delta(), 0);
    EXPECT_FALSE(none->renormalised());

    const auto mc = densityDiffusion::New
    (
        dict("densityDiffusion { type molteniColagrossi; delta 0.2; }")
    );
    EXPECT_EQ(mc->type(), "molteniColagrossi");
    EXPECT_EQ(mc->delta(), 0.2);
    EXPECT_FALSE(mc->renormalised());

    // Coefficients from <type>Coeffs
    const auto ds = densityDiffusion::New
    (
        dict
        (
            "densityDiffusion { type deltaSPH; deltaSPHCoeffs"
            " { delta 0.05; renormalisationInterval 3; } }"
        )
    );
    EXPECT_EQ(ds->type(), "deltaSPH");
    EXPECT_EQ(ds->delta(), 0.05);
    EXPECT_TRUE(ds->renormalised());
    EXPECT_EQ(ds->renormalisationInterval(), 3);
}


TEST(densityDiffusion, unknownTypeAndBadCoefficientsAreFatal)
{
    const std::string unknown = fatalMessage
    (
        []{ densityDiffusion::New(dict("densityDiffusion { type antuono; }")); }
    );
    EXPECT_NE(unknown.find("antuono"), std::string::npos) << unknown;
    EXPECT_NE(unknown.find("deltaSPH"), std::string::npos) << unknown;
    EXPECT_NE(unknown.find("molteniColagrossi"), std::string::npos)
        << unknown;

    EXPECT_NE
    (
        fatalMessage
        (
            []{ densityDiffusion::New
                (dict("densityDiffusion { type deltaSPH; delta -1; }")); }
        ).find("delta"),
        std::string::npos
    );
    EXPECT_NE
    (
        fatalMessage
        (
            []{ densityDiffusion::New
                (dict("densityDiffusion { type molteniColagrossi; dleta 1; }"));
            }
        ).find("dleta"),
        std::string::npos
    );
}


TEST(densityDiffusion, pairTermsLeaveTheirLinearFieldsAlone)
{
    // Molteni-Colagrossi with the hydrostatic correction: a hydrostatic
    // column (rho_a - rho_b = rho0 g.r_ab/c^2) diffuses nothing, a
    // uniform one does
    const auto mc = densityDiffusion::New
    (
        dict("densityDiffusion { type molteniColagrossi; }")
    );
    const vector g(0, 0, -9.81);
    const scalar rho0 = 1000, c = 20;
    const vector hf(mc->linearField(rho0, g, c));
    EXPECT_NEAR(hf.z(), -rho0*9.81/(c*c), 1e-12);
    const vector r(0.003, -0.002, 0.011);
    const scalar hydro = hf & r;
    EXPECT_NEAR
    (
        molteniColagrossi::pairTerm::departure
        (
            hydro, r.x(), r.y(), r.z(), hf.x(), hf.y(), hf.z(), 0, 0, 0
        ),
        0,
        1e-14
    );
    EXPECT_NEAR
    (
        molteniColagrossi::pairTerm::departure
        (
            0, r.x(), r.y(), r.z(), hf.x(), hf.y(), hf.z(), 0, 0, 0
        ),
        -hydro,
        1e-14
    );

    // delta-SPH: any linear field G.r, the gradients of both particles
    // summed (2 G)
    const vector G(3.5, -1.25, 40);
    EXPECT_NEAR
    (
        deltaSPH::pairTerm::departure
        (
            G & r, r.x(), r.y(), r.z(), 0, 0, 0, 2*G.x(), 2*G.y(), 2*G.z()
        ),
        0,
        1e-13
    );
    EXPECT_FALSE(noDensityDiffusion::pairTerm::active);
    EXPECT_TRUE(deltaSPH::pairTerm::renormalised);
    EXPECT_FALSE(molteniColagrossi::pairTerm::renormalised);
}


TEST(pressureGradient, formsAgreeInClearWaterAndFollowTheirFormulas)
{
    const auto fd = pressureGradient::New(dict(""));
    const auto sd =
        pressureGradient::New(dict("pressureGradient superficialDensity;"));
    EXPECT_EQ(fd->type(), "fluidDensity");
    EXPECT_EQ(sd->type(), "superficialDensity");

    const scalar p = 1234.5, rb = 1003.2, sum = -0.75;
    const vector drdt(0.1, -0.2, 0.3);
    const vector gradEps(5, 7, -11);

    // eps = 1: identical
    EXPECT_EQ(fd->invEps(1), sd->invEps(1));
    EXPECT_EQ(fd->pressureTerm(p, rb, 1), sd->pressureTerm(p, rb, 1));
    EXPECT_EQ
    (
        fd->continuityRate(sum, 1, rb, drdt, nullptr),
        sd->continuityRate(sum, 1, rb, drdt, nullptr)
    );

    // A mixture: rho = rhoBar/eps
    const scalar e = 0.6;
    EXPECT_NEAR(fd->invEps(e), 1/e, 1e-15);
    EXPECT_EQ(sd->invEps(e), 1);
    EXPECT_NEAR(fd->pressureTerm(p, rb, e), p/(e*sqr(rb/e)), 1e-15);
    EXPECT_NEAR(sd->pressureTerm(p, rb, e), p/sqr(rb), 1e-15);
    EXPECT_NEAR
    (
        fd->continuityRate(sum, e, rb, drdt, &gradEps),
        e*sum + (rb/e)*(drdt & gradEps),
        1e-12
    );
    EXPECT_EQ(sd->continuityRate(sum, e, rb, drdt, &gradEps), sum);
    EXPECT_TRUE(fd->holdsFluidDensity());
    EXPECT_FALSE(sd->holdsFluidDensity());

    const std::string msg = fatalMessage
    (
        []{ pressureGradient::New(dict("pressureGradient mixture;")); }
    );
    EXPECT_NE(msg.find("mixture"), std::string::npos) << msg;
    EXPECT_NE(msg.find("superficialDensity"), std::string::npos) << msg;
}


TEST(transportVelocity, boundedXsphIsTheConvexBoundOfThePapers)
{
    const auto bounded = transportVelocity::New(dict("xsph 0.4;"));
    const auto paper =
        transportVelocity::New(dict("transportVelocity xsph; xsph 0.4;"));
    const auto none = transportVelocity::New
    (
        dict("transportVelocity none; xsphContinuity true;")
    );
    EXPECT_EQ(bounded->type(), "boundedXsph");
    EXPECT_TRUE(none->continuityWithDrift());

    const vector X(0.3, -0.1, 2.0);

    // Bulk (S < 1): the paper's XSPH
    EXPECT_EQ(bounded->correction(X, 0.855), paper->correction(X, 0.855));
    EXPECT_NEAR(mag(paper->correction(X, 0.855) - 0.4*X), 0, 1e-15);

    // Crowded (S = 3): divided by S, so that the own velocity keeps the
    // weight 1 - eps_XSPH
    EXPECT_NEAR(mag(bounded->correction(X, 3) - (0.4/3)*X), 0, 1e-15);
    EXPECT_EQ(none->correction(X, 3), vector::zero);

    EXPECT_NE
    (
        fatalMessage([]{ transportVelocity::New(dict("xsph 1.5;")); })
            .find("xsph"),
        std::string::npos
    );
    const std::string msg = fatalMessage
    (
        []{ transportVelocity::New(dict("transportVelocity shifting;")); }
    );
    EXPECT_NE(msg.find("boundedXsph"), std::string::npos) << msg;
}


TEST(summationDensityRelaxation, latticeSumAndWeights)
{
    const scalar dx = 0.01, h = 1.3*dx;
    const auto kernel = sphKernel::New(dict("kernel cubicSpline;"), h);

    const summationDensityRelaxation off(dict(""), *kernel, dx);
    EXPECT_FALSE(off.active());

    const summationDensityRelaxation relax
    (
        dict("densityRelaxation { timeScale 0.2; }"), *kernel, dx
    );
    ASSERT_TRUE(relax.active());

    // The cubic spline summed over the lattice at h = 1.3 dx (0.9973)
    EXPECT_NEAR(relax.latticeKernelSum(), 0.9973, 5e-4);

    const scalar m = 1000*pow3(dx), dx3 = pow3(dx);
    const scalar S = relax.latticeKernelSum();
    const scalar sw = 1010*S;           // summation density 1010
    const scalar invTau = 1/relax.timeScale();

    // Full kernel, clear water: (rhoSum - rhoBar)/tau
    EXPECT_NEAR
    (
        relax.rate(sw, vector::zero, m, 1000, 1, h, dx3, invTau),
        (1010 - 1000)/0.2,
        1e-9
    );
    // At rest on the summation density: nothing
    EXPECT_NEAR
    (
        relax.rate(sw, vector::zero, m, 1010, 1, h, dx3, invTau), 0, 1e-9
    );
    // A kernel cut at the surface (centroid offset 0.2 h): nothing
    EXPECT_EQ
    (
        relax.rate(sw, vector(0, 0, 0.2*h*sw), m, 1000, 1, h, dx3, invTau),
        0
    );
    // In a bed of grains (eps below 0.95): nothing
    EXPECT_EQ
    (
        relax.rate(sw, vector::zero, m, 1000, 0.9, h, dx3, invTau), 0
    );

    EXPECT_NE
    (
        fatalMessage
        (
            [&]{ summationDensityRelaxation
                 (dict("densityRelaxation { timeScale -1; }"), *kernel, dx); }
        ).find("timeScale"),
        std::string::npos
    );
}


TEST(sphTimeStepControl, smallestOfItsCriteria)
{
    const sphTimeStepControl ts(dict("timeStep { CFL 0.4; force 0.3; }"));
    const scalar h = 0.013, c = 30, nu = 1e-6;

    // Acoustic CFL at rest without forces
    EXPECT_NEAR(ts.maxDeltaT(h, c, nu, 0, 0, GREAT), 0.4*h/c, 1e-15);
    // Velocity adds to c
    EXPECT_NEAR(ts.maxDeltaT(h, c, nu, 4, 0, GREAT), 0.4*h/(c + 2), 1e-15);
    // A large acceleration
    EXPECT_NEAR
    (
        ts.maxDeltaT(h, c, nu, 0, sqr(1e6), GREAT),
        0.3*std::sqrt(h/1e6),
        1e-15
    );
    // Viscous: 0.125 h^2/nu for a viscous fluid
    EXPECT_NEAR(ts.maxDeltaT(h, c, 10, 0, 0, GREAT), 0.125*h*h/10, 1e-15);
    // The walls' bound
    EXPECT_EQ(ts.maxDeltaT(h, c, nu, 0, 0, 1e-7), 1e-7);

    const std::string msg = fatalMessage
    (
        []{ sphTimeStepControl(dict("timeStep { cfl 0.1; }")); }
    );
    EXPECT_NE(msg.find("cfl"), std::string::npos) << msg;
    EXPECT_NE
    (
        fatalMessage
        (
            []{ sphTimeStepControl(dict("timeStep { CFL 0; }")); }
        ).find("CFL"),
        std::string::npos
    );
}


// ************************************************************************* //
