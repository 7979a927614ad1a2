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
    Impact tests of the grains (demCloud with its walls, as in a case):
      - normal impact on a flat STL wall and on another sphere: measured
        restitution within 1 % of the input e = 0.5, 0.9 (and 1), contact
        duration within 2 % of Hertz theory (Johnson's closed form for
        the elastic contact; for damped contacts the same Hertz problem
        with Tsuji's damping, integrated to 1e-5 in units m* = K = v = 1)
      - oblique impact: gross sliding against the rigid-body impulse
        theory (tangential restitution and rebound spin), sticking with
        the reversal of the contact-point velocity of Maw, Barber and
        Fawcett (1976), against an independent fine integration of the
        same model; the transition at tan(theta) = 7/2 mu (1 + e)
      - a free two-sphere collision (offset, spinning, friction, damping)
        conserves linear and angular momentum to round-off
      - a sphere at the bottom of a rotating drum is carried up by
        friction: it slides until it rolls with 2/7 of the wall speed
        (after 2V/(7 mu g)), then rises as a rolling pendulum to
        h = 7/10 v^2/g

\*---------------------------------------------------------------------------*/

#include <gtest/gtest.h>

#include "demCloud.H"
#include "demTestCase.H"

using namespace Foam;
using namespace demTest;

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace
{

const scalar d = 2.7e-3;            // glass bead of the dam break
const scalar R = 0.5*d;
const scalar rhoGlass = 2500;
const scalar mGlass = rhoGlass*constant::mathematical::pi/6*d*d*d;

//- Time step control: the tests set the step, the DEM must not sub-cycle
const std::string oneStep
(
    "rayleighFraction 100; nStepsPerContact 1e-3;\n"
);

std::string laws(const bool tangentialDamping = true)
{
    return
        "normalModel hertz; dampingModel tsuji; tangentialModel mindlin;"
        " mindlinCoeffs { damping "
      + std::string(tangentialDamping ? "yes" : "no") + "; }\n";
}

const std::string floorWall
(
    "walls { floor { file \"floor.stl\"; material steel; } }"
);


struct impactResult
{
    scalar e;           // normal restitution
    scalar duration;    // contact duration
    vector U;           // rebound velocity (of grain 0)
    vector omega;       // rebound spin (of grain 0)
};


//- Hertz-Tsuji contact duration of the pair (Rstar, mstar, Estar) at
//  speed v: tau(alpha) in units (m*/K)^(2/5) v^(-1/5)
scalar theoryDuration
(
    const demCloud& grains,
    const scalar alpha,
    const scalar Rstar,
    const scalar mstar,
    const scalar Estar,
    const scalar v
)
{
    scalar e, tau;
    grains.damping().unitImpact(grains.normalModel(), alpha, e, tau, 40000);
    const scalar K = 4.0/3.0*Estar*Foam::sqrt(Rstar);
    return tau*Foam::pow(mstar/K, 0.4)*Foam::pow(v, -0.2);
}


//- Sphere (d, glass) hitting the floor z = 0 with velocity U0, spin w0
impactResult wallImpact
(
    const scalar e,
    const scalar mu,
    const vector& U0,
    const vector& w0,
    const scalar stepsPerContact,
    const bool tangentialDamping = true,
    scalar* theory = nullptr
)
{
    const fileName dir
    (
        makeCase(laws(tangentialDamping) + materials(e, mu) + oneStep, floorWall)
    );
    writePlaneSTL(dir/"constant"/"triSurface"/"floor.stl", 0.05, 4);
    autoPtr<Time> runTime(makeTime(dir));
    wallList walls(runTime());
    demCloud grains(runTime(), walls);

    const label glass = grains.speciesIndex("glass");
    const scalar vn = -U0.z();
    const auto& p = grains.pairProperties()(glass, grains.wallMaterials()[0]);
    const scalar tc = theoryDuration(grains, p.alpha, R, mGlass, p.Estar, vn);
    if (theory)
    {
        *theory = tc;
    }
    const scalar dt = tc/stepsPerContact;
    runTime().setDeltaT(dt, false);

    // Start a few steps above the wall
    grains.addParticle(point(0.001, -0.002, R + 3.5*dt*vn), U0, w0, d, glass);

    scalar tIn = -1, tOut = -1;
    scalar gapOld = grains.positions()[0].z() - R;
    for (label step = 0; step < 100*stepsPerContact; ++step)
    {
        ++runTime();
        walls.move();
        grains.evolve();
        const scalar gap = grains.positions()[0].z() - R;
        const scalar t = runTime().value();
        if (tIn < 0 && gap <= 0 && gapOld > 0)
        {
            tIn = t - dt*gap/(gap - gapOld);
        }
        if (tIn > 0 && gap > 0 && gapOld <= 0)
        {
            tOut = t - dt*gap/(gap - gapOld);
        }
        gapOld = gap;
        if (tOut > 0 && gap > 5*dt*vn)
        {
            break;
        }
    }

    return impactResult
    {
        grains.U()[0].z()/vn, tOut - tIn, grains.U()[0], grains.omega()[0]
    };
}


//- Head-on impact of two equal spheres, relative speed v
impactResult pairImpact
(
    const scalar e,
    const scalar v,
    const scalar stepsPerContact,
    scalar* theory = nullptr
)
{
    const fileName dir(makeCase(laws() + materials(e, 0.2) + oneStep));
    autoPtr<Time> runTime(makeTime(dir));
    wallList walls(runTime());
    demCloud grains(runTime(), walls);

    const label glass = grains.speciesIndex("glass");
    const auto& p = grains.pairProperties()(glass, glass);
    const scalar tc =
        theoryDuration(grains, p.alpha, 0.5*R, 0.5*mGlass, p.Estar, v);
    if (theory)
    {
        *theory = tc;
    }
    const scalar dt = tc/stepsPerContact;
    runTime().setDeltaT(dt, false);

    const scalar gap0 = 3.5*dt*v;
    grains.addParticle(point(-R - 0.5*gap0, 0, 0), vector(0.5*v, 0, 0), Zero,
        d, glass);
    grains.addParticle(point(R + 0.5*gap0, 0, 0), vector(-0.5*v, 0, 0), Zero,
        d, glass);

    auto gapOf = [&]()
    {
        return mag(grains.positions()[0] - grains.positions()[1]) - d;
    };
    auto relU = [&]()
    {
        // Grains may be reordered by the neighbour search: use ids
        const label a = (grains.ids()[0] == 0 ? 0 : 1);
        return grains.U()[1 - a].x() - grains.U()[a].x();
    };

    scalar tIn = -1, tOut = -1;
    scalar gapOld = gapOf();
    for (label step = 0; step < 100*stepsPerContact; ++step)
    {
        ++runTime();
        walls.move();
        grains.evolve();
        const scalar gap = gapOf();
        const scalar t = runTime().value();
        if (tIn < 0 && gap <= 0 && gapOld > 0)
        {
            tIn = t - dt*gap/(gap - gapOld);
        }
        if (tIn > 0 && gap > 0 && gapOld <= 0)
        {
            tOut = t - dt*gap/(gap - gapOld);
        }
        gapOld = gap;
        if (tOut > 0 && gap > 5*dt*v)
        {
            break;
        }
    }

    return impactResult{relU()/v, tOut - tIn, Zero, Zero};
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

TEST(normalImpact, sphereOnWallRestitutionAndDuration)
{
    for (const scalar e : {0.5, 0.9})
    {
        scalar tTheory;
        const impactResult r =
            wallImpact(e, 0.2, vector(0, 0, -1), Zero, 100, true, &tTheory);
        EXPECT_NEAR(r.e, e, 0.01*e) << "e = " << e;
        EXPECT_NEAR(r.duration, tTheory, 0.02*tTheory) << "e = " << e;
        std::cout
            << "    wall impact e_in " << e << ": e " << r.e
            << ", duration " << r.duration << " s, theory " << tTheory
            << " s (" << 100*(r.duration/tTheory - 1) << " %)" << std::endl;
    }
}


TEST(normalImpact, elasticSphereOnWallMatchesHertzClosedForm)
{
    // e = 1: Johnson's t = 2.868 (m*^2/(R* E*^2 v))^(1/5)
    const scalar v = 0.5;
    const impactResult r = wallImpact(1.0, 0.2, vector(0, 0, -v), Zero, 100);
    const scalar Estar =
        1/((1 - 0.04)/1e8 + (1 - 0.09)/2e11);
    const scalar tH =
        2.868*Foam::pow(sqr(mGlass)/(R*sqr(Estar)*v), 0.2);
    EXPECT_NEAR(r.e, 1, 0.002);
    EXPECT_NEAR(r.duration, tH, 0.02*tH);
    std::cout
        << "    elastic wall impact: e " << r.e << ", duration "
        << r.duration << " s, Hertz " << tH << " s" << std::endl;

    // With e = 0.9 the duration is within 2 % of the elastic Hertz time too
    const impactResult r9 = wallImpact(0.9, 0.2, vector(0, 0, -v), Zero, 100);
    EXPECT_NEAR(r9.duration, tH, 0.02*tH);
}


TEST(normalImpact, sphereOnSphereRestitutionAndDuration)
{
    for (const scalar e : {0.5, 0.9})
    {
        scalar tTheory;
        const impactResult r = pairImpact(e, 1.0, 100, &tTheory);
        EXPECT_NEAR(r.e, e, 0.01*e) << "e = " << e;
        EXPECT_NEAR(r.duration, tTheory, 0.02*tTheory) << "e = " << e;
        std::cout
            << "    pair impact e_in " << e << ": e " << r.e
            << ", duration " << r.duration << " s, theory " << tTheory
            << " s (" << 100*(r.duration/tTheory - 1) << " %)" << std::endl;
    }
}


TEST(normalImpact, restitutionIndependentOfSpeedAndStep)
{
    for (const scalar v : {0.05, 0.5, 3.0})
    {
        const impactResult r = wallImpact(0.9, 0.2, vector(0, 0, -v), Zero, 50);
        EXPECT_NEAR(r.e, 0.9, 0.009) << "v = " << v;
    }
}


TEST(obliqueImpact, grossSlidingMatchesImpulseTheory)
{
    // Sliding throughout when tan(theta) > 7/2 mu (1 + e)
    // (v_n small: rigid-body theory has the torque arm R, the grain has
    // R - delta)
    const scalar e = 0.9, mu = 0.2, vn = 0.1;
    for (const scalar tanTheta : {2.0, 3.0, 5.0})
    {
        const scalar vt = tanTheta*vn;
        const impactResult r =
            wallImpact(e, mu, vector(vt, 0, -vn), Zero, 100);
        const scalar J = mu*(1 + r.e)*vn;       // tangential impulse / m
        EXPECT_NEAR(r.U.x(), vt - J, 0.01*(vt - J)) << tanTheta;
        EXPECT_NEAR(r.omega.y(), 2.5*J/R, 0.01*2.5*J/R) << tanTheta;
        EXPECT_NEAR(r.omega.x(), 0, 1e-9*r.omega.y());
        EXPECT_NEAR(r.U.y(), 0, 1e-12);
        // Tangential restitution of the contact point
        const scalar et = (r.U.x() - R*r.omega.y())/vt;
        EXPECT_NEAR(et, 1 - 3.5*mu*(1 + e)/tanTheta, 0.01);
    }
}


TEST(obliqueImpact, partialSlipMatchesReferenceAndReverses)
{
    // Below the gross-sliding limit the tangential spring sticks for part
    // of the contact and springs back.  In the normalised variables of
    // Maw, Barber and Fawcett (1976) and Thornton et al. (2011),
    // Psi = kappa v_t,cp/(mu v_n), kappa = 4 G*/E*, the rebound Psi2 is
    // negative (the contact point leaves backwards) for intermediate
    // Psi1, and tends to Psi1 for Psi1 -> 0 with this stiffness ratio.
    // Reference: the same Hertz/Tsuji/Mindlin model integrated
    // independently (explicit, 100x finer steps, spring capped at mu Fn).
    const scalar e = 0.9, mu = 0.5, vn = 1;
    const scalar E1 = 1e8, n1 = 0.2, E2 = 2e11, n2 = 0.3;
    const scalar Estar = 1/((1 - n1*n1)/E1 + (1 - n2*n2)/E2);
    const scalar Gstar = 1/((2 - n1)*2*(1 + n1)/E1 + (2 - n2)*2*(1 + n2)/E2);
    const scalar kappa = 4*Gstar/Estar;
    scalar alpha;
    {
        const fileName dir(makeCase(laws(false) + materials(e, mu) + oneStep));
        autoPtr<Time> runTime(makeTime(dir));
        wallList walls(runTime());
        demCloud grains(runTime(), walls);
        alpha = grains.pairProperties()(0, 0).alpha;
    }

    for (const scalar tanTheta : {0.2, 1.7})
    {
        const scalar vt = tanTheta*vn;
        scalar tc;
        const impactResult r =
            wallImpact(e, mu, vector(vt, 0, -vn), Zero, 200, false, &tc);
        const scalar vcp = r.U.x() - R*r.omega.y();

        // Reference
        const scalar m = mGlass, I = 0.1*m*d*d;
        const scalar K = 4.0/3.0*Estar*Foam::sqrt(R);
        const scalar h = tc/20000;
        scalar z = -1e-15, vz = -vn, vx = vt, w = 0, xi = 0;
        for (label k = 0; k < 2000000 && z < 0; ++k)
        {
            const scalar delta = -z;
            const scalar Fe = K*Foam::pow(delta, 1.5);
            const scalar Fn =
                max(Fe + alpha*Foam::sqrt(m*Fe/delta)*(-vz), scalar(0));
            const scalar arm = R - delta;
            xi += h*(vx - arm*w);
            const scalar kt = 8*Gstar*Foam::sqrt(R*delta);
            scalar Ft = -kt*xi;
            if (mag(Ft) > mu*Fn)
            {
                Ft = sign(Ft)*mu*Fn;
                xi = -Ft/kt;
            }
            vz += h*Fn/m;
            vx += h*Ft/m;
            w += h*(-arm*Ft)/I;
            z += h*vz;
        }
        const scalar vcpRef = vx - R*w;

        // (the spin of a nearly elastic stick is a small residual: compared
        // as R omega, on the scale of v_t, like v_cp)
        EXPECT_NEAR(vcp, vcpRef, 0.02*vt) << tanTheta;
        EXPECT_NEAR(R*r.omega.y(), R*w, 0.02*vt) << tanTheta;
        const scalar psi1 = kappa*vt/(mu*vn);
        const scalar psi2 = kappa*vcp/(mu*r.U.z());
        if (tanTheta > 1)
        {
            EXPECT_LT(psi2, -0.2*psi1);     // reversed
        }
        else
        {
            EXPECT_GT(psi2, 0.9*psi1);      // nearly elastic stick
        }
        std::cout
            << "    oblique impact tan(theta) " << tanTheta << ": Psi1 "
            << psi1 << ", Psi2 " << psi2 << ", v_cp'/v_cp " << vcp/vt
            << " (reference " << vcpRef/vt << ")" << std::endl;
    }
}


TEST(collision, freeTwoSphereCollisionConservesMomentum)
{
    const fileName dir
    (
        makeCase(laws() + materials(0.7, 0.4) + "nStepsPerContact 60;\n")
    );
    autoPtr<Time> runTime(makeTime(dir));
    wallList walls(runTime());
    demCloud grains(runTime(), walls);
    runTime().setDeltaT(2e-6, false);

    // Off-centre, spinning, different sizes
    grains.addParticle(point(0, 0, 0), vector(0.8, 0.1, -0.05),
        vector(30, -50, 80), 3e-3, 0);
    grains.addParticle(point(4e-3, 1.2e-3, 0.4e-3), vector(-0.6, 0, 0.1),
        vector(-10, 100, 5), 2e-3, 0);

    const vector P0 = grains.linearMomentum();
    const vector L0 = grains.angularMomentum();
    const scalar pScale = mGlass*1;
    const scalar lScale = pScale*5e-3;

    label contactSteps = 0;
    for (label step = 0; step < 4000; ++step)
    {
        ++runTime();
        walls.move();
        grains.evolve();
        contactSteps += (grains.nPairContacts() > 0);
        EXPECT_LT(mag(grains.linearMomentum() - P0), 1e-13*pScale);
        EXPECT_LT(mag(grains.angularMomentum() - L0), 1e-13*lScale);
    }
    EXPECT_GT(contactSteps, 10);
    EXPECT_EQ(grains.nPairContacts(), 0);   // they separated

    // Energy was dissipated (e < 1, friction)
    std::cout
        << "    |dP|/P = " << mag(grains.linearMomentum() - P0)/pScale
        << ", |dL|/L = " << mag(grains.angularMomentum() - L0)/lScale
        << std::endl;
}


TEST(rolling, constantTorqueDeceleratesRollingSphere)
{
    // A sphere rolling without slip on a floor against a rolling
    // resistance couple mu_r R m g decelerates at 5/7 mu_r g
    const scalar muR = 0.05, g = 9.81, v0 = 0.1, dS = 0.01;
    const fileName dir
    (
        makeCase
        (
            laws() + materials(0.9, 0.5)
          + "rollingModel constantTorque; constantTorqueCoeffs { mu "
          + num(muR) + "; }\n",
            floorWall,
            "(0 0 -9.81)",
            1e-4
        )
    );
    writePlaneSTL(dir/"constant"/"triSurface"/"floor.stl", 0.5, 2);
    autoPtr<Time> runTime(makeTime(dir));
    wallList walls(runTime());
    demCloud grains(runTime(), walls);

    // Resting on the floor (static overlap), rolling along +x
    const scalar mS = rhoGlass*constant::mathematical::pi/6*pow3(dS);
    const auto& p = grains.pairProperties()(0, grains.wallMaterials()[0]);
    const scalar K = 4.0/3.0*p.Estar*Foam::sqrt(0.5*dS);
    const scalar delta0 = Foam::pow(mS*g/K, 2.0/3.0);
    grains.addParticle(point(-0.1, 0, 0.5*dS - delta0), vector(v0, 0, 0),
        vector(0, v0/(0.5*dS), 0), dS, 0);

    while (runTime().value() < 0.1 - 1e-12)
    {
        ++runTime();
        walls.move();
        grains.evolve();
    }
    const scalar vTheory = v0 - 5.0/7.0*muR*g*0.1;
    EXPECT_NEAR(grains.U()[0].x(), vTheory, 0.02*vTheory);
    EXPECT_NEAR(grains.omega()[0].y()*0.5*dS, grains.U()[0].x(), 0.01*vTheory);
    std::cout
        << "    rolling resistance: v(0.1 s) " << grains.U()[0].x()
        << ", theory " << vTheory << std::endl;
}


TEST(drum, sphereCarriedUpByFriction)
{
    const scalar Rd = 0.1, dS = 0.01, Omega = 2, mu = 0.8, g = 9.81;
    const scalar rho = Rd - 0.5*dS;        // radius of the centre path
    const scalar V = Omega*Rd;             // wall speed

    const fileName dir
    (
        makeCase
        (
            laws() + materials(0.9, mu),
            "walls { drum { file \"drum.stl\"; material steel;"
            " solidBodyMotionFunction rotatingMotion; origin (0 0 0);"
            " axis (0 0 1); omega " + num(Omega) + "; } }",
            "(0 -9.81 0)",
            1e-4
        )
    );
    writeCylinderSTL(dir/"constant"/"triSurface"/"drum.stl", Rd, -0.02, 0.02,
        720);
    autoPtr<Time> runTime(makeTime(dir));
    wallList walls(runTime());
    demCloud grains(runTime(), walls);
    EXPECT_NEAR(mag(grains.g() - vector(0, -g, 0)), 0, 1e-12);

    // At rest, touching the bottom (the facets are at radius Rd
    // cos(pi/720) at their middle)
    const scalar rIn = Rd*Foam::cos(constant::mathematical::pi/720);
    grains.addParticle(point(0, -(rIn - 0.5*dS), 0), Zero, Zero, dS, 0);

    const scalar tSlip = 2*V/(7*mu*g);
    const scalar T = constant::mathematical::twoPi*Foam::sqrt(7*rho/(5*g));
    scalar vPeak = 0, tPeak = 0, hMax = 0, tMax = 0, vRoll = -1;
    const scalar y0 = grains.positions()[0].y();
    while (runTime().value() < tSlip + 0.4*T)
    {
        ++runTime();
        walls.move();
        grains.evolve();
        const point& x = grains.positions()[0];
        const scalar v = mag(grains.U()[0]);
        if (vRoll < 0 && runTime().value() >= 2*tSlip)
        {
            vRoll = v;
        }
        if (v > vPeak)
        {
            vPeak = v;
            tPeak = runTime().value();
        }
        if (x.y() - y0 > hMax)
        {
            hMax = x.y() - y0;
            tMax = runTime().value();
        }
    }

    // Carried in the direction of the wall (rotation about +z: +x at the
    // bottom) and up
    EXPECT_GT(grains.positions()[0].x(), 0);
    // Rolling from t_slip on: v = 2V/7 cos(omega_p (t - t_slip)), the
    // pendulum frequency omega_p = 2 pi/T
    const scalar vTheory =
        2*V/7*Foam::cos(constant::mathematical::twoPi/T*tSlip);
    EXPECT_NEAR(vRoll, vTheory, 0.02*vTheory);
    EXPECT_NEAR(tPeak, tSlip, 0.05*tSlip);
    EXPECT_NEAR(hMax, 0.7*sqr(2*V/7)/g, 0.04*0.7*sqr(2*V/7)/g);
    EXPECT_NEAR(tMax, tSlip + 0.25*T, 0.05*(tSlip + 0.25*T));
    std::cout
        << "    drum: v at 2 t_slip " << vRoll << " (theory " << vTheory
        << "), peak " << vPeak << " (2V/7 = " << 2*V/7 << ") at "
        << tPeak << " s (" << tSlip << "), rise " << hMax << " m ("
        << 0.7*sqr(2*V/7)/g << ") at " << tMax << " s ("
        << tSlip + 0.25*T << ")" << std::endl;
}


// ************************************************************************* //
