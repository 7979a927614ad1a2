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
    The density diffusion of Molteni & Colagrossi (2009) damps the acoustic
    waves of weakly compressible SPH at the rate of its continuum limit,
    D rho/Dt += delta h c lap(rho), and without it nothing does.  A free
    cube of water (no walls, no gravity) started with the density of its
    fundamental acoustic mode,
    \verbatim
        rho = rho0 (1 + a cos(pi x'/L) cos(pi y'/L) cos(pi z'/L)),
        x' = x - L/2 ...,    k^2 = 3 pi^2/L^2 (p = 0 on the faces),
    \endverbatim
    rings at omega = c k, and its acoustic energy
    E = sum_a m_a (|u_a|^2/2 + c^2 (rho_a - rho0)^2/(2 rho0^2)) decays as
    exp(-delta h c k^2 t).  The drum separator relies on this: without the
    diffusion, the collapse of its prefill leaves the pool ringing at
    0.4 m/s rms (doc/drumSeparator/validation.md, "The pool's acoustic
    noise").

\*---------------------------------------------------------------------------*/

#include <gtest/gtest.h>

#include "sphTestCase.H"
#include "mathematicalConstants.H"

using namespace Foam;

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace
{

// The cube: L = 0.2 m at dx = 0.01 (h = 0.013 m, c = 10 maxVelocity
// = 15 m/s); the mode's density amplitude
const scalar cubeL = 0.2;
const scalar soundSpeed = 15;
const scalar amplitude = 1e-3;

//- Acoustic energy of the cube (J), at t = 0 and each step to endTime
List<scalar> cubeEnergy
(
    const std::string& densityDiffusion,
    const scalar endTime
)
{
    using constant::mathematical::pi;

    const fileName dir
    (
        sphTest::makeCase
        (
            sphTest::fluidDict
            (
                "cubicSpline",
                "densityDiffusion " + densityDiffusion,
                "min (0 0 0); max (0.2 0.2 0.2);"
            )
        )
    );
    autoPtr<Time> runTime(sphTest::makeTime(dir));
    autoPtr<wallList> walls(sphTest::makeWalls(*runTime, ""));
    sphCloud fluid(*runTime, *walls);
    EXPECT_EQ(fluid.size(), 8000);
    EXPECT_DOUBLE_EQ(fluid.c(), soundSpeed);

    const scalar rho0 = fluid.rho0();
    forAll(fluid.rho(), i)
    {
        const point& x = fluid.positions()[i];
        fluid.rho()[i] =
            rho0
           *(
                1
              + amplitude
               *std::cos(pi*(x.x() - cubeL/2)/cubeL)
               *std::cos(pi*(x.y() - cubeL/2)/cubeL)
               *std::cos(pi*(x.z() - cubeL/2)/cubeL)
            );
    }
    fluid.updateRates();

    const scalar c2 = sqr(soundSpeed);
    auto energy = [&]()
    {
        scalar e = 0;
        forAll(fluid.rho(), i)
        {
            e += fluid.mass()[i]
               *(
                    magSqr(fluid.U()[i])/2
                  + c2*sqr(fluid.rho()[i] - rho0)/(2*sqr(rho0))
                );
        }
        return e;
    };

    DynamicList<scalar> E;
    E.append(energy());
    while (runTime->value() < endTime)
    {
        runTime->setDeltaT(fluid.maxDeltaT());
        sphTest::step(*runTime, *walls, fluid);
        E.append(energy());
    }
    Info<< "densityDiffusion " << densityDiffusion.c_str() << ": E(0) "
        << E.first() << " J, E(" << runTime->value() << " s) " << E.last()
        << " J in " << E.size() - 1 << " steps" << endl;

    return List<scalar>(std::move(E));
}


//- Decay rate (1/s) of E from the step times of the run (fixed by c)
scalar decayRate(const List<scalar>& E, const scalar endTime)
{
    return std::log(E.first()/E.last())/endTime;
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

TEST(densityDiffusion, dampsTheAcousticModeOfACube)
{
    using constant::mathematical::pi;

    const scalar h = 0.013;
    const scalar k2 = 3*sqr(pi/cubeL);
    const scalar endTime = 0.05;        // 3.3 periods, 290 steps

    const List<scalar> none(cubeEnergy("{ type none; }", endTime));
    const List<scalar> full
    (
        cubeEnergy("{ type molteniColagrossi; delta 0.1; }", endTime)
    );
    const List<scalar> half
    (
        cubeEnergy("{ type molteniColagrossi; delta 0.05; }", endTime)
    );

    const scalar expect = 0.1*h*soundSpeed*k2;
    const scalar rateNone = decayRate(none, endTime);
    const scalar rateFull = decayRate(full, endTime);
    const scalar rateHalf = decayRate(half, endTime);
    Info<< "energy decay rate: none " << rateNone << ", delta 0.1 "
        << rateFull << ", delta 0.05 " << rateHalf << " 1/s; continuum "
        << "limit for delta 0.1: " << expect << " 1/s" << endl;

    // Without diffusion the leapfrog and the pair forces conserve it
    // (measured 0.03/s, 1/400 of the diffusion's rate: Morris viscosity)
    EXPECT_LT(rateNone, 0.01*expect);

    // The continuum limit, less near the free surface: within 2h of it
    // (59 % of this cube's particles) the sum is one-sided and misses the
    // neighbours beyond, so the rate can only be lower; measured -15 %
    EXPECT_LT(rateFull, expect);
    EXPECT_GT(rateFull, 0.7*expect);

    // Linear in delta (delta h k/2 = 0.018: weak damping); measured 0.504
    EXPECT_NEAR(rateHalf/rateFull, 0.5, 0.02);

    // Monotone: every step loses energy (the diffusion only dissipates)
    label rises = 0;
    for (label i = 1; i < full.size(); ++i)
    {
        rises += (full[i] > full[i - 1]);
    }
    EXPECT_EQ(rises, 0);
}


namespace
{

//- The free cube with the linear density rho0 (1 + a.(x - L/2)), at rest,
//  its rates evaluated; faces(i, d) counts the cube's faces within d
struct linearCube
{
    const vector a;
    fileName dir;
    autoPtr<Time> runTime;
    autoPtr<wallList> walls;
    autoPtr<sphCloud> fluid;

    linearCube(const std::string& densityDiffusion, const vector& grad)
    :
        a(grad),
        dir
        (
            sphTest::makeCase
            (
                sphTest::fluidDict
                (
                    "cubicSpline",
                    "densityDiffusion " + densityDiffusion,
                    "min (0 0 0); max (0.2 0.2 0.2);"
                )
            )
        ),
        runTime(sphTest::makeTime(dir)),
        walls(sphTest::makeWalls(*runTime, "")),
        fluid(new sphCloud(*runTime, *walls))
    {
        const scalar rho0 = fluid->rho0();
        const point centre(cubeL/2, cubeL/2, cubeL/2);
        forAll(fluid->rho(), i)
        {
            fluid->rho()[i] =
                rho0*(1 + (a & (fluid->positions()[i] - centre)));
        }
        fluid->updateRates();
    }

    label faces(const label i, const scalar d) const
    {
        const point& x = fluid->positions()[i];
        label n = 0;
        for (direction c = 0; c < 3; ++c)
        {
            n += (x[c] < d) + (x[c] > cubeL - d);
        }
        return n;
    }
};

// rho/rho0 from 0.85 to 1.15 over the cube
const vector linearGradient(0.5, -1, 1.5);

} // End anonymous namespace


TEST(densityDiffusion, deltaSphGradientIsExactForALinearField)
{
    const linearCube cube("{ type deltaSPH; delta 0.1; }", linearGradient);
    const sphCloud& fluid = *cube.fluid;
    const vectorField& grad = fluid.densityGradient();
    ASSERT_EQ(grad.size(), fluid.size());

    // The renormalised gradient M^-1 sum_b V_b (rho_b - rho_a) grad W is
    // exact for a linear field wherever M can be inverted: in the bulk,
    // and where the kernel is cut, at a face (M about I/2), an edge and a
    // corner (I/8).  The plain sum is half the gradient at a face.
    const vector expect(fluid.rho0()*linearGradient);
    const scalar h = fluid.h();
    scalar errBulk = 0, errCut = 0;
    label nCut = 0;
    forAll(grad, i)
    {
        const scalar err = mag(grad[i] - expect);
        if (cube.faces(i, 2*h) == 0)
        {
            errBulk = max(errBulk, err);
        }
        else
        {
            errCut = max(errCut, err);
            ++nCut;
        }
    }
    Info<< "deltaSPH gradient of a linear field: largest error "
        << errBulk/mag(expect) << " (bulk), " << errCut/mag(expect)
        << " (" << nCut << " particles within 2h of a face)" << endl;
    EXPECT_GT(nCut, 4000);
    EXPECT_LT(errBulk, 1e-9*mag(expect));
    EXPECT_LT(errCut, 1e-9*mag(expect));
}


TEST(densityDiffusion, deltaSphLeavesALinearFieldAlone)
{
    // The diffusion flux of a linear field, at rest (the continuity term
    // vanishes): Molteni-Colagrossi's sum is a Laplacian only where the
    // kernel is whole; where it is cut it adds 2 grad rho . sum_b V_b
    // grad_a W_ab, a flux of density out of the bulk into the face layer
    // (the drum's pool: doc/drumSeparator/validation.md, "Water that
    // packs").  delta-SPH
    // subtracts the renormalised gradients and leaves the field alone.
    const linearCube mc
    (
        "{ type molteniColagrossi; delta 0.1; hydrostaticCorrection false; }",
        linearGradient
    );
    const linearCube ds("{ type deltaSPH; delta 0.1; }", linearGradient);

    // Size of the cut's flux: 2 delta c |grad rho|
    const scalar scale =
        2*0.1*soundSpeed*mc.fluid->rho0()*mag(linearGradient);
    const scalar h = mc.fluid->h();

    scalar mcBulk = 0, mcFace = 0;
    forAll(mc.fluid->drhodt(), i)
    {
        const scalar r = mc.fluid->drhodt()[i];
        if (mc.faces(i, 2*h) == 0)
        {
            mcBulk = max(mcBulk, mag(r));
        }
        else if (mc.faces(i, 2*h) == 1)
        {
            mcFace = max(mcFace, mag(r));
        }
    }

    // delta-SPH: zero wherever the gradients are exact, i.e. everywhere
    scalar dsMax = 0;
    forAll(ds.fluid->drhodt(), i)
    {
        dsMax = max(dsMax, mag(ds.fluid->drhodt()[i]));
    }
    Info<< "density rate of a linear field at rest, per 2 delta c |grad rho|:"
        << " molteniColagrossi " << mcBulk/scale << " (bulk), "
        << mcFace/scale << " (at a face); deltaSPH " << dsMax/scale
        << " (all particles)" << endl;

    // Molteni-Colagrossi: in the bulk only the second-order rest (V_b
    // varies with rho_b), at a face the first-order flux
    EXPECT_GT(mcFace, 0.2*scale);
    EXPECT_LT(mcBulk, 0.1*mcFace);
    EXPECT_LT(dsMax, 1e-9*scale);
}



TEST(densityDiffusion, sparseMomentsFollowTheGradientOfEverySweep)
{
    // renormalisationInterval 5: M_a of the first sweep serves the next
    // four.  The free cube of the linear field expands (its density
    // spans 0.85-1.15 rho0), so its particles move; the stale M_a departs
    // from the fresh one by the neighbours' relative displacement over h,
    // and so does the gradient.
    linearCube every("{ type deltaSPH; delta 0.1; }", linearGradient);
    linearCube sparse
    (
        "{ type deltaSPH; delta 0.1; renormalisationInterval 5; }",
        linearGradient
    );
    const pointField x0(every.fluid->positions());
    Map<label> slot0;
    forAll(every.fluid->ids(), i)
    {
        slot0.insert(every.fluid->ids()[i], i);
    }

    // updateRates() made two sweeps; three steps make the 5th
    for (label s = 0; s < 3; ++s)
    {
        sphTest::step(*every.runTime, *every.walls, *every.fluid);
        sphTest::step(*sparse.runTime, *sparse.walls, *sparse.fluid);
    }
    ASSERT_EQ(every.fluid->size(), sparse.fluid->size());
    ASSERT_EQ(every.fluid->ids(), sparse.fluid->ids());

    // Largest displacement since the sum, by id (storage order may change)
    scalar disp = 0;
    forAll(every.fluid->positions(), i)
    {
        disp = max
        (
            disp,
            mag
            (
                every.fluid->positions()[i]
              - x0[slot0[every.fluid->ids()[i]]]
            )
        );
    }
    const scalar h = every.fluid->h();
    const scalar g = every.fluid->rho0()*mag(linearGradient);
    const scalar diff = max
    (
        mag(every.fluid->densityGradient() - sparse.fluid->densityGradient())
    );

    Info<< "sparse moments: largest difference of the gradient "
        << diff/g << " of |grad rho|, largest displacement " << disp/h
        << " h" << endl;

    // The interval is honoured (M_a stale), and its error is of the order
    // of the relative displacement: 2 disp/h bounds the neighbours' one
    EXPECT_GT(disp, 0);
    EXPECT_GT(diff, 0.01*g*(2*disp/h));
    EXPECT_LT(diff, 2*g*(2*disp/h));
}

// ************************************************************************* //
