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
    Wall forces: the default (no 'type') is Monaghan's (1994) force with
    r0 = dx/2 and D = maxVelocity^2; the corner models (sum adds every
    contact, angleWeighted lets the facets of a smooth wall act as one
    surface and keeps perpendicular walls additive); the tabulated
    Monaghan-Kajtar force against a direct quadrature; an unknown type
    lists the valid ones.

\*---------------------------------------------------------------------------*/

#include <gtest/gtest.h>

#include "sphWallForce.H"
#include "IStringStream.H"
#include "mathematicalConstants.H"

using namespace Foam;

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace
{

dictionary wallDict(const std::string& s)
{
    IStringStream is(s);
    return dictionary(is);
}

wallContact contact(const vector& n, const scalar d)
{
    return wallContact{0, 0, point(Zero), n/mag(n), d, vector(Zero), 0};
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

TEST(sphWallForce, defaultIsMonaghan1994)
{
    const scalar dx = 0.02;
    autoPtr<sphWallForce> wf
    (
        sphWallForce::New(wallDict(""), dx, 1.3*dx, 16)
    );
    EXPECT_EQ(wf->type(), word("monaghan"));
    EXPECT_DOUBLE_EQ(wf->range(), 0.5*dx);
    EXPECT_EQ(wf->f(0.5*dx), 0);
    EXPECT_EQ(wf->f(dx), 0);

    // D [(r0/r)^12 - (r0/r)^4]/r
    const scalar r0 = 0.5*dx;
    const scalar r = 0.8*r0;
    const scalar x = r0/r;
    EXPECT_NEAR(wf->f(r), 16*(pow(x, 12) - pow(x, 4))/r, 1e-9*wf->f(r));
    EXPECT_GT(wf->f(0.5*r0), wf->f(r));
    EXPECT_EQ(wf->corners(), sphWallForce::SUM);
}


TEST(sphWallForce, cornerModels)
{
    const scalar dx = 0.02;
    autoPtr<sphWallForce> sum
    (
        sphWallForce::New(wallDict("D 10;"), dx, 1.3*dx, 1)
    );
    autoPtr<sphWallForce> aw
    (
        sphWallForce::New(wallDict("D 10; corners angleWeighted;"), dx,
        1.3*dx, 1)
    );
    const scalar d1 = 0.4*dx;
    const scalar d2 = 0.45*dx;

    // Box corner: perpendicular walls add up in both models
    {
        List<wallContact> c(2);
        c[0] = contact(vector(0, 0, 1), d1);
        c[1] = contact(vector(1, 0, 0), d2);
        const vector expected(sum->f(d2), 0, sum->f(d1));
        EXPECT_LT(mag(sum->force(c) - expected), 1e-12*mag(expected));
        EXPECT_LT(mag(aw->force(c) - expected), 1e-12*mag(expected));
    }

    // Concave fold of a faceted wall (5 degrees): sum nearly doubles the
    // force, angleWeighted gives about the nearest facet's alone
    {
        const scalar a = 5*constant::mathematical::pi/180;
        List<wallContact> c(2);
        c[0] = contact(vector(0, 0, 1), d1);
        c[1] = contact(vector(std::sin(a), 0, std::cos(a)), d2);
        const scalar f1 = sum->f(d1);
        const scalar f2 = sum->f(d2);
        EXPECT_NEAR(mag(sum->force(c)), f1 + f2, 0.01*(f1 + f2));
        EXPECT_NEAR(mag(aw->force(c)), f1, 0.01*f1);

        // Order of the contacts does not matter
        List<wallContact> r(2);
        r[0] = c[1];
        r[1] = c[0];
        EXPECT_LT(mag(aw->force(r) - aw->force(c)), 1e-12*f1);
    }

    // A wall facing the other way (narrow gap) always acts in full
    {
        List<wallContact> c(2);
        c[0] = contact(vector(0, 0, 1), d1);
        c[1] = contact(vector(0, 0, -1), d2);
        const vector expected(0, 0, aw->f(d1) - aw->f(d2));
        EXPECT_LT(mag(aw->force(c) - expected), 1e-12*aw->f(d1));
    }
}


TEST(sphWallForce, monaghanKajtarMatchesQuadrature)
{
    const scalar dx = 0.02;
    const scalar h = 1.3*dx;
    const scalar K = 0.5;
    autoPtr<sphWallForce> wf
    (
        sphWallForce::New
        (
            wallDict("type monaghanKajtar; K 0.5;"), dx, h, 1
        )
    );
    EXPECT_DOUBLE_EQ(wf->range(), 2*h);
    EXPECT_EQ(wf->f(2*h), 0);
    EXPECT_EQ(wf->f(3*h), 0);

    auto Phi = [](const scalar q)
    {
        return q < 2 ? 1.77/32*(1 + 2.5*q + 2*q*q)*pow5(2 - q) : 0.0;
    };
    const scalar pi = constant::mathematical::pi;
    EXPECT_NEAR(wf->f(0), 2*pi*1.77*K/sqr(dx), 1e-9*wf->f(0));

    // f(d) = 2 pi K d/dx^2 int_d^{2h} Phi(r/h)/r^2 dr (Simpson)
    scalar fPrev = GREAT;
    for (const scalar d : {0.1*h, 0.385*h, h, 1.5*h})
    {
        const label n = 20000;
        const scalar step = (2*h - d)/n;
        scalar I = 0;
        for (label k = 0; k <= n; ++k)
        {
            const scalar r = d + k*step;
            const scalar w = (k == 0 || k == n) ? 1 : (k % 2 ? 4 : 2);
            I += w*Phi(r/h)/sqr(r);
        }
        I *= step/3;
        const scalar expected = 2*pi*K*d/sqr(dx)*I;
        EXPECT_NEAR(wf->f(d), expected, 1e-3*expected) << "d/h " << d/h;
        EXPECT_LT(wf->f(d), fPrev);
        fPrev = wf->f(d);
    }
}


TEST(sphWallForce, unknownTypeListsValidOnes)
{
    FatalIOError.throwExceptions();
    bool caught = false;
    try
    {
        sphWallForce::New(wallDict("type ghostParticles;"), 0.02, 0.026, 1);
    }
    catch (const Foam::IOerror& err)
    {
        caught = true;
        const std::string msg(err.message());
        EXPECT_NE(msg.find("ghostParticles"), std::string::npos) << msg;
        EXPECT_NE(msg.find("monaghanKajtar"), std::string::npos) << msg;
    }
    FatalIOError.dontThrowExceptions();
    EXPECT_TRUE(caught);
}


TEST(sphWallForce, badCoefficientsAreFatal)
{
    FatalIOError.throwExceptions();
    EXPECT_THROW
    (
        sphWallForce::New(wallDict("D -1;"), 0.02, 0.026, 1),
        Foam::IOerror
    );
    EXPECT_THROW
    (
        sphWallForce::New(wallDict("p1 2; p2 4;"), 0.02, 0.026, 1),
        Foam::IOerror
    );
    EXPECT_THROW
    (
        sphWallForce::New(wallDict("corners average;"), 0.02, 0.026, 1),
        Foam::IOerror
    );
    FatalIOError.dontThrowExceptions();
}


// ************************************************************************* //
