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
    Unit tests of the contact laws on their own (contactPair in, force
    out): the Hertz law against its formula, the restitution-to-damping
    map of Tsuji's damping (and the sqrt(2) trap of the mass convention),
    the Coulomb limit of the Mindlin spring, the oddness of the laws in the
    pair (Newton's third law to the bit) and the run-time selection errors.

\*---------------------------------------------------------------------------*/

#include <gtest/gtest.h>

#include "hertz.H"
#include "hooke.H"
#include "tsuji.H"
#include "mindlin.H"
#include "constantTorque.H"
#include "contactPropertyTable.H"
#include "IStringStream.H"
#include "Random.H"
#include "mathematicalConstants.H"

using namespace Foam;

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace
{

dictionary dictOf(const char* s)
{
    IStringStream is(s);
    return dictionary(is);
}


contactPair unitPair()
{
    contactPair c;
    c.delta = 1e-5;
    c.normal = vector(0, 0, 1);
    c.vRel = vector(0, 0, -1);
    c.dsRel = Zero;
    c.Rstar = 1e-3;
    c.mstar = 1e-5;
    c.Estar = 5e7;
    c.Gstar = 2e7;
    c.alpha = 0.1;
    c.mu = 0.3;
    c.omegaRel = Zero;
    c.Istar = 1e-11;
    c.deltaT = 1e-6;
    return c;
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

TEST(contactLaws, hertzForceMatchesAnalytic)
{
    const dictionary dict(dictOf("normalModel hertz;"));
    autoPtr<normalContactModel> hertz(normalContactModel::New(dict));
    EXPECT_EQ(hertz->type(), word("hertz"));

    contactPair c(unitPair());
    for (const scalar delta : {1e-8, 1e-6, 3e-5, 1e-4})
    {
        c.delta = delta;
        const scalar F = 4.0/3.0*c.Estar*Foam::sqrt(c.Rstar)*Foam::pow(delta, 1.5);
        EXPECT_NEAR(hertz->force(c), F, 1e-13*F);
    }

    // Elastic contact duration, Johnson eq. 11.24
    const scalar t = hertz->contactTime(1e-3, 1e-5, 5e7, 2);
    EXPECT_NEAR
    (
        t,
        2.868*Foam::pow(sqr(1e-5)/(1e-3*sqr(5e7)*2), 0.2),
        1e-12
    );
}


TEST(contactLaws, hookeForceAndDuration)
{
    const dictionary dict
    (
        dictOf("normalModel hooke; hookeCoeffs { stiffness 2000; }")
    );
    autoPtr<normalContactModel> hooke(normalContactModel::New(dict));
    contactPair c(unitPair());
    EXPECT_NEAR(hooke->force(c), 2000*c.delta, 1e-15);
    EXPECT_NEAR(hooke->contactTime(1, 0.5, 1, 1),
        constant::mathematical::pi*Foam::sqrt(0.5/2000), 1e-14);
}


TEST(contactLaws, tsujiAlphaFromRestitution)
{
    const dictionary dict(dictOf("normalModel hertz; dampingModel tsuji;"));
    autoPtr<normalContactModel> hertz(normalContactModel::New(dict));
    autoPtr<dampingModel> tsuji(dampingModel::New(dict));

    // With the reduced mass in the damping term (independently checked
    // with a Python RK4 integration: 0.0766 and 0.5708)
    const scalar a09 = tsuji->alpha(0.9, hertz());
    const scalar a05 = tsuji->alpha(0.5, hertz());
    EXPECT_NEAR(a09, 0.0766, 5e-4);
    EXPECT_NEAR(a05, 0.5708, 2e-3);
    EXPECT_EQ(tsuji->alpha(1, hertz()), 0);

    // The map reproduces e on a finer integration
    for (const scalar e : {0.3, 0.5, 0.7, 0.9, 0.95})
    {
        scalar eOut, tc;
        tsuji->unitImpact(hertz(), tsuji->alpha(e, hertz()), eOut, tc, 20000);
        EXPECT_NEAR(eOut, e, 1e-4*e) << "e = " << e;
    }

    // The trap: the same alpha used with the particle mass (m = 2 m*)
    // instead of the reduced one is a factor sqrt(2) in eta and misses
    // e = 0.9 by far more than 1 %
    scalar eWrong, tc;
    tsuji->unitImpact(hertz(), Foam::sqrt(2.0)*a09, eWrong, tc, 20000);
    EXPECT_GT(mag(eWrong - 0.9), 0.03);

    // The linearised map sqrt(5)|ln e|/sqrt(ln^2 e + pi^2) is only
    // approximate for Hertz: off by ~8 % in e at e = 0.5
    const scalar lnE = Foam::log(0.5);
    const scalar aLin =
        Foam::sqrt(5.0)*mag(lnE)/Foam::sqrt(sqr(lnE) + sqr(constant::mathematical::pi));
    scalar eLin;
    tsuji->unitImpact(hertz(), aLin, eLin, tc, 20000);
    EXPECT_GT(eLin - 0.5, 0.02);
}


TEST(contactLaws, tsujiDampingForm)
{
    const dictionary dict(dictOf("normalModel hertz; dampingModel tsuji;"));
    autoPtr<normalContactModel> hertz(normalContactModel::New(dict));
    autoPtr<dampingModel> tsuji(dampingModel::New(dict));

    contactPair c(unitPair());
    const scalar K = 4.0/3.0*c.Estar*Foam::sqrt(c.Rstar);
    const scalar Fe = hertz->force(c);
    // eta = alpha sqrt(m* K) delta^(1/4), F_d = -eta v_n
    const scalar eta = c.alpha*Foam::sqrt(c.mstar*K)*Foam::pow(c.delta, 0.25);
    EXPECT_NEAR(tsuji->force(c, Fe), eta*1.0, 1e-12*eta);
}


TEST(contactLaws, mindlinSpringAndCoulombLimit)
{
    const dictionary dict
    (
        dictOf("tangentialModel mindlin; mindlinCoeffs { damping no; }")
    );
    autoPtr<tangentialContactModel> mindlin(tangentialContactModel::New(dict));

    contactPair c(unitPair());
    c.vRel = vector(1, 0, 0);
    const scalar kt = 8*c.Gstar*Foam::sqrt(c.Rstar*c.delta);
    const scalar Fn = 1.0;

    // Small displacement: elastic spring
    vector xi(Zero);
    c.dsRel = vector(1e-9, 0, 0);
    vector Ft = mindlin->force(c, Fn, xi);
    EXPECT_NEAR(mag(xi - vector(1e-9, 0, 0)), 0, 1e-20);
    EXPECT_NEAR(mag(Ft + kt*xi), 0, 1e-12);

    // History accumulates
    Ft = mindlin->force(c, Fn, xi);
    EXPECT_NEAR(xi.x(), 2e-9, 1e-20);

    // Large displacement: sliding at mu Fn, spring at the limit
    c.dsRel = vector(1e-3, 0, 0);
    Ft = mindlin->force(c, Fn, xi);
    EXPECT_NEAR(mag(Ft), c.mu*Fn, 1e-12);
    EXPECT_LT(Ft.x(), 0);
    EXPECT_NEAR(mag(kt*xi), c.mu*Fn, 1e-12);

    // Normal component of the displacement ignored; spring rotated into
    // a tilted tangent plane keeps its length
    xi = vector(1e-9, 0, 0);
    c.normal = normalised(vector(1, 0, 10));
    c.dsRel = 1e-6*c.normal;
    mindlin->force(c, Fn, xi);
    EXPECT_NEAR(mag(xi), 1e-9, 1e-22);
    EXPECT_NEAR(xi & c.normal, 0, 1e-22);
}


TEST(contactLaws, lawsAreOddInThePair)
{
    // Seen from the partner, normal, relative velocity and history change
    // sign: every force must change sign exactly (Newton's third law
    // to the bit, hence momentum conservation to round-off)
    const dictionary dict
    (
        dictOf
        (
            "normalModel hertz; dampingModel tsuji; tangentialModel mindlin;"
        )
    );
    autoPtr<normalContactModel> hertz(normalContactModel::New(dict));
    autoPtr<dampingModel> tsuji(dampingModel::New(dict));
    autoPtr<tangentialContactModel> mindlin(tangentialContactModel::New(dict));

    Random rnd(7);
    for (label trial = 0; trial < 1000; ++trial)
    {
        contactPair a(unitPair());
        a.delta = 1e-5*rnd.sample01<scalar>();
        a.normal = normalised(rnd.sample01<vector>() - vector::uniform(0.5));
        a.vRel = rnd.sample01<vector>() - vector::uniform(0.5);
        a.dsRel = 1e-6*(rnd.sample01<vector>() - vector::uniform(0.5));
        contactPair b(a);
        b.normal = -a.normal;
        b.vRel = -a.vRel;
        b.dsRel = -a.dsRel;

        vector xiA = 1e-7*(rnd.sample01<vector>() - vector::uniform(0.5));
        vector xiB = -xiA;

        const scalar FeA = hertz->force(a);
        const scalar FeB = hertz->force(b);
        const scalar FnA = max(FeA + tsuji->force(a, FeA), scalar(0));
        const scalar FnB = max(FeB + tsuji->force(b, FeB), scalar(0));
        ASSERT_EQ(FnA, FnB);

        const vector FtA = mindlin->force(a, FnA, xiA);
        const vector FtB = mindlin->force(b, FnB, xiB);
        for (direction k = 0; k < 3; ++k)
        {
            ASSERT_EQ(FtA[k], -FtB[k]);
            ASSERT_EQ(xiA[k], -xiB[k]);
        }
    }
}


TEST(contactLaws, rollingResistanceTorque)
{
    // Default: none
    autoPtr<rollingResistanceModel> none
    (
        rollingResistanceModel::New(dictOf("normalModel hertz;"))
    );
    EXPECT_FALSE(none->active());

    autoPtr<rollingResistanceModel> ct
    (
        rollingResistanceModel::New
        (
            dictOf("rollingModel constantTorque; constantTorqueCoeffs { mu 0.01; }")
        )
    );
    ASSERT_TRUE(ct->active());

    contactPair c(unitPair());
    c.omegaRel = vector(0, 30, 40);
    const scalar Fn = 0.5;
    // Against the relative rotation, mu_r R* Fn
    vector M = ct->torque(c, Fn);
    EXPECT_NEAR(mag(M), 0.01*c.Rstar*Fn, 1e-18);
    EXPECT_NEAR((M & c.omegaRel)/(mag(M)*mag(c.omegaRel)), -1, 1e-12);

    // Limited so that it does not reverse a slow rotation within a step
    c.omegaRel = vector(1e-4, 0, 0);
    M = ct->torque(c, Fn);
    EXPECT_NEAR(mag(M), c.Istar*1e-4/c.deltaT, 1e-20);

    // Odd in the pair
    contactPair b(c);
    b.normal = -c.normal;
    b.omegaRel = -c.omegaRel;
    const vector Mb = ct->torque(b, Fn);
    for (direction k = 0; k < 3; ++k)
    {
        EXPECT_EQ(M[k], -Mb[k]);
    }

    FatalIOError.throwExceptions();
    EXPECT_THROW
    (
        rollingResistanceModel::New(dictOf("rollingModel spin;")),
        Foam::IOerror
    );
    FatalIOError.dontThrowExceptions();
}


TEST(contactLaws, pairPropertiesFromMaterials)
{
    const dictionary dict
    (
        dictOf
        (
            "normalModel hertz; dampingModel tsuji;"
            " materials { a { E 1e8; nu 0.2; e 0.9; mu 0.2; rho 2500; }"
            " b { E 2e11; nu 0.3; e 0.5; mu 0.4; } }"
            " interactions { ab { materials (b a); mu 0.6; } }"
        )
    );
    List<demMaterial> mats(2);
    mats[0] = demMaterial("a", dict.subDict("materials").subDict("a"));
    mats[1] = demMaterial("b", dict.subDict("materials").subDict("b"));
    autoPtr<normalContactModel> hertz(normalContactModel::New(dict));
    autoPtr<dampingModel> tsuji(dampingModel::New(dict));
    contactPropertyTable table(mats, dict, hertz(), tsuji());

    const scalar Ea = 1e8, Eb = 2e11, na = 0.2, nb = 0.3;
    EXPECT_NEAR(table(0, 1).Estar,
        1/((1 - na*na)/Ea + (1 - nb*nb)/Eb), 1e-6);
    EXPECT_NEAR(table(0, 0).Estar, Ea/(2*(1 - na*na)), 1e-6);
    const scalar Ga = Ea/(2*(1 + na)), Gb = Eb/(2*(1 + nb));
    EXPECT_NEAR(table(1, 0).Gstar, 1/((2 - na)/Ga + (2 - nb)/Gb), 1e-6);
    EXPECT_NEAR(table(0, 1).e, 0.7, 1e-15);
    EXPECT_NEAR(table(0, 1).mu, 0.6, 1e-15);
    EXPECT_NEAR(table(1, 0).mu, 0.6, 1e-15);
    EXPECT_NEAR(table(1, 1).mu, 0.4, 1e-15);
    EXPECT_NEAR(table(0, 0).alpha, tsuji->alpha(0.9, hertz()), 1e-15);
}


TEST(contactLaws, unknownModelListsValidChoices)
{
    FatalIOError.throwExceptions();
    FatalError.throwExceptions();

    const dictionary dict(dictOf("normalModel hurtz;"));
    try
    {
        normalContactModel::New(dict);
        FAIL() << "no error for an unknown normal model";
    }
    catch (const Foam::IOerror& err)
    {
        const std::string msg(err.message());
        EXPECT_NE(msg.find("hurtz"), std::string::npos) << msg;
        EXPECT_NE(msg.find("hertz"), std::string::npos) << msg;
        EXPECT_NE(msg.find("hooke"), std::string::npos) << msg;
    }

    EXPECT_THROW
    (
        dampingModel::New(dictOf("dampingModel viscous;")),
        Foam::IOerror
    );
    EXPECT_THROW
    (
        tangentialContactModel::New(dictOf("tangentialModel stick;")),
        Foam::IOerror
    );
    // Missing entry
    EXPECT_THROW(normalContactModel::New(dictOf("foo 1;")), Foam::IOerror);
    // Bad material value
    EXPECT_THROW
    (
        demMaterial("x", dictOf("E -1; nu 0.2; e 0.9; mu 0.2;")),
        Foam::IOerror
    );
    EXPECT_THROW
    (
        demMaterial("x", dictOf("E 1e8; nu 0.2; e 1.5; mu 0.2;")),
        Foam::IOerror
    );
    // Misspelt optional entries: a material's rho, a pair's mu, a model's
    // coefficients
    EXPECT_THROW
    (
        demMaterial
        (
            "x", dictOf("E 1e8; nu 0.2; e 0.9; mu 0.2; density 2500;")
        ),
        Foam::IOerror
    );
    {
        const dictionary dict
        (
            dictOf
            (
                "normalModel hertz; dampingModel tsuji;"
                " materials { a { E 1e8; nu 0.2; e 0.9; mu 0.2; } }"
                " interactions { aa { materials (a a); friction 0.6; } }"
            )
        );
        List<demMaterial> mats(1);
        mats[0] = demMaterial("a", dict.subDict("materials").subDict("a"));
        autoPtr<normalContactModel> hertz(normalContactModel::New(dict));
        autoPtr<dampingModel> tsuji(dampingModel::New(dict));
        EXPECT_THROW
        (
            contactPropertyTable(mats, dict, hertz(), tsuji()),
            Foam::IOerror
        );
    }
    EXPECT_THROW
    (
        tangentialContactModel::New
        (
            dictOf("tangentialModel mindlin; mindlinCoeffs { damp off; }")
        ),
        Foam::IOerror
    );

    FatalIOError.dontThrowExceptions();
    FatalError.dontThrowExceptions();
}


// ************************************************************************* //
