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
    Drag laws: values against numbers computed by hand from the published
    formulas, limits, and the run-time selection.

\*---------------------------------------------------------------------------*/

#include <gtest/gtest.h>

#include "diFelice.H"
#include "schillerNaumann.H"
#include "stokes.H"
#include "IStringStream.H"
#include "mathematicalConstants.H"

using namespace Foam;

namespace
{

dictionary dragDict(const word& type, const string& extra = "")
{
    IStringStream is("dragModel " + type + ";" + extra);
    return dictionary(is);
}

const scalar pi = constant::mathematical::pi;

}


TEST(dragModels, diFeliceCoefficients)
{
    // Re = 300: C_d = (0.63 + 4.8/sqrt(300))^2, chi = 3.7 - 0.65 exp(-(1.5
    // - log10(300))^2/2), by hand
    EXPECT_NEAR(dragModels::diFelice::Cd(300), 0.822881442806, 1e-11);
    EXPECT_NEAR(dragModels::diFelice::chi(300), 3.29673682453, 1e-10);
    // chi peaks at 3.7 - 0.65 = 3.05 at Re = 10^1.5, tends to 3.7 both ways
    EXPECT_NEAR(dragModels::diFelice::chi(std::pow(10.0, 1.5)), 3.05, 1e-14);
    EXPECT_NEAR(dragModels::diFelice::chi(1e-10), 3.7, 1e-12);
    EXPECT_NEAR(dragModels::diFelice::chi(1e10), 3.7, 1e-12);
}


TEST(dragModels, diFeliceForceByHand)
{
    autoPtr<dragModel> drag = dragModel::New(dragDict("diFelice"));
    EXPECT_EQ(drag->type(), "diFelice");

    // (d, eps, |u - v|) -> |F_D| from 1/8 C_d rho pi d^2 |Ur|^2 eps^(2-chi),
    // rho = 1000, nu = 1e-6 (computed by hand with Re = eps d |Ur|/nu)
    const scalar cases[4][4] =
    {
        {0.003,  1.0, 0.1,    2.90830308243e-05},   // Re 300
        {0.0027, 0.6, 0.02,   4.24975294965e-06},   // Re 32.4
        {0.004,  0.9, 0.5,    1.02252140218e-03},   // Re 1800
        {0.001,  0.4, 1e-4,   1.12099630662e-08}    // Re 0.04
    };

    for (const auto& c : cases)
    {
        const vector Ur(0, -c[2], 0);
        const vector F = drag->F(c[0], c[1], Ur, 1000, 1e-6);
        EXPECT_NEAR(F.y()/(-c[3]), 1, 1e-10) << "d " << c[0] << " eps " << c[1];
        EXPECT_EQ(F.x(), 0);
        EXPECT_EQ(F.z(), 0);
    }
}


TEST(dragModels, diFeliceZeroSlipLimit)
{
    dragModels::diFelice drag(dragDict("diFelice"));

    // K -> 1/8 rho pi d^2 eps^(2-3.7) 4.8^2 nu/(eps d) = 2.88 pi mu d eps^-2.7
    const scalar d = 0.003, eps = 0.7, rho = 1000, nu = 1e-6;
    const scalar K0 = 2.88*pi*rho*nu*d*std::pow(eps, -2.7);
    EXPECT_NEAR(drag.K(d, eps, 0, rho, nu)/K0, 1, 1e-12);
    EXPECT_NEAR(drag.K(d, eps, 1e-12, rho, nu)/K0, 1, 1e-4);

    const vector F = drag.F(d, eps, vector::zero, rho, nu);
    EXPECT_EQ(mag(F), 0);
}


TEST(dragModels, schillerNaumannByHand)
{
    autoPtr<dragModel> drag = dragModel::New(dragDict("schillerNaumann"));

    // Re = 300, eps = 1: C_d = 24/300 (1 + 0.15 300^0.687) = 0.683898, by hand
    const scalar d = 0.003, rho = 1000, nu = 1e-6, u = 0.1;
    const scalar Cd = 24.0/300*(1 + 0.15*std::pow(300.0, 0.687));
    EXPECT_NEAR(dragModels::schillerNaumann::Cd(300), Cd, 1e-14);
    EXPECT_NEAR(Cd, 0.683897940, 1e-9);
    EXPECT_NEAR
    (
        drag->K(d, 1, u, rho, nu),
        0.125*Cd*rho*pi*d*d*u,
        1e-16
    );
    // Newton regime
    EXPECT_EQ(dragModels::schillerNaumann::Cd(2000), 0.44);

    // Voidage exponent n = 3.65 (Wen & Yu): eps^(2 - n) at the eps-based Re
    const scalar eps = 0.5;
    const scalar Re = eps*d*u/nu;
    const scalar Cd2 = 24/Re*(1 + 0.15*std::pow(Re, 0.687));
    EXPECT_NEAR
    (
        drag->K(d, eps, u, rho, nu)
       /(0.125*Cd2*rho*pi*d*d*u*std::pow(eps, 2 - 3.65)),
        1,
        1e-12
    );

    autoPtr<dragModel> drag2 =
        dragModel::New
        (
            dragDict("schillerNaumann", " schillerNaumannCoeffs { n 2; }")
        );
    EXPECT_NEAR
    (
        drag2->K(d, eps, u, rho, nu)/(0.125*Cd2*rho*pi*d*d*u),
        1,
        1e-12
    );
}


TEST(dragModels, stokesByHand)
{
    autoPtr<dragModel> drag = dragModel::New(dragDict("stokes"));

    const scalar d = 0.001, rho = 1000, nu = 1e-6;
    // 3 pi mu d, independent of the slip
    EXPECT_NEAR(drag->K(d, 1, 0.3, rho, nu), 3*pi*1e-3*d, 1e-18);
    EXPECT_NEAR
    (
        drag->K(d, 0.5, 0.0, rho, nu),
        3*pi*1e-3*d*std::pow(0.5, 1 - 3.7),
        1e-16
    );
}


TEST(dragModels, lawsAgreeInTheirCommonLimit)
{
    // Creeping flow, eps = 1: all three give K ~ 3 pi mu d (Di Felice's
    // C_d -> 23.04/Re, so 2.88/3 of Stokes)
    autoPtr<dragModel> df = dragModel::New(dragDict("diFelice"));
    autoPtr<dragModel> sn = dragModel::New(dragDict("schillerNaumann"));
    autoPtr<dragModel> st = dragModel::New(dragDict("stokes"));

    const scalar d = 1e-4, nu = 1e-6, rho = 1000, u = 1e-6;   // Re = 1e-4
    const scalar K = st->K(d, 1, u, rho, nu);
    EXPECT_NEAR(sn->K(d, 1, u, rho, nu)/K, 1, 1e-3);
    EXPECT_NEAR(df->K(d, 1, u, rho, nu)/K, 0.96, 1e-2);
}


TEST(dragModels, unknownModelIsAnIOError)
{
    FatalIOError.throwExceptions();
    EXPECT_THROW(dragModel::New(dragDict("noSuchDrag")), Foam::IOerror);
    FatalIOError.dontThrowExceptions();
}


TEST(dragModels, misspeltCoefficientIsAnIOError)
{
    // n is optional (default 3.65): "nExp" would otherwise be ignored
    const dictionary good
    (
        IStringStream("dragModel schillerNaumann; schillerNaumannCoeffs"
            " { n 3.1; }")()
    );
    EXPECT_NO_THROW(dragModel::New(good));

    FatalIOError.throwExceptions();
    try
    {
        dragModel::New
        (
            dictionary
            (
                IStringStream("dragModel schillerNaumann;"
                    " schillerNaumannCoeffs { nExp 3.1; }")()
            )
        );
        FAIL() << "no error for a misspelt coefficient";
    }
    catch (const Foam::IOerror& err)
    {
        const std::string msg(err.message());
        EXPECT_NE(msg.find("nExp"), std::string::npos) << msg;
        EXPECT_NE(msg.find("schillerNaumannCoeffs"), std::string::npos)
            << msg;
    }
    FatalIOError.dontThrowExceptions();
}

// ************************************************************************* //
