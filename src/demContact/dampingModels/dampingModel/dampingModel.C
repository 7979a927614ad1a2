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

\*---------------------------------------------------------------------------*/

#include "dampingModel.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(dampingModel, 0);
    defineRunTimeSelectionTable(dampingModel, dictionary);
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::dampingModel::dampingModel(const dictionary& dict, const word& type)
:
    coeffDict_(dict.optionalSubDict(type + "Coeffs"))
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::dampingModel::unitImpact
(
    const normalContactModel& normal,
    const scalar alpha,
    scalar& e,
    scalar& duration,
    const label nSteps
) const
{
    contactPair c;
    c.delta = 0;
    c.normal = vector(0, 0, 1);
    c.vRel = Zero;
    c.dsRel = Zero;
    c.Rstar = 1;
    c.mstar = 1;
    c.Estar = 0.75;
    c.Gstar = 0.75;
    c.alpha = alpha;
    c.mu = 0;
    c.omegaRel = Zero;
    c.Istar = 0.1;
    c.deltaT = 0;

    // Acceleration of the overlap: delta'' = -max(F_e + F_d, 0)/m*
    auto accel = [&](const scalar delta, const scalar deltaDot)
    {
        if (delta <= 0)
        {
            return scalar(0);
        }
        c.delta = delta;
        c.vRel = vector(0, 0, -deltaDot);
        const scalar Fe = normal.force(c);
        return -max(Fe + force(c, Fe), scalar(0));
    };

    const scalar tElastic = normal.contactTime(1, 1, 0.75, 1);
    const scalar h = tElastic/nSteps;

    scalar x = 0, v = 1, t = 0;
    for (label step = 0; step < 1000*nSteps; ++step)
    {
        const scalar k1x = v;
        const scalar k1v = accel(x, v);
        const scalar k2x = v + 0.5*h*k1v;
        const scalar k2v = accel(x + 0.5*h*k1x, k2x);
        const scalar k3x = v + 0.5*h*k2v;
        const scalar k3v = accel(x + 0.5*h*k2x, k3x);
        const scalar k4x = v + h*k3v;
        const scalar k4v = accel(x + h*k3x, k4x);

        const scalar x1 = x + h/6*(k1x + 2*k2x + 2*k3x + k4x);
        const scalar v1 = v + h/6*(k1v + 2*k2v + 2*k3v + k4v);

        if (x1 <= 0 && step > 0)
        {
            // Separation inside the step: interpolate the crossing
            const scalar f = x/(x - x1);
            duration = t + f*h;
            e = -(v + f*(v1 - v));
            return;
        }
        x = x1;
        v = v1;
        t += h;
    }

    FatalErrorInFunction
        << "the unit impact with alpha = " << alpha << " did not end"
        << " (overdamped contact law?)" << exit(FatalError);
}


Foam::scalar Foam::dampingModel::alpha
(
    const scalar e,
    const normalContactModel& normal
) const
{
    if (!(e > 0 && e <= 1))
    {
        FatalErrorInFunction
            << "restitution coefficient must be in (0, 1], got " << e
            << exit(FatalError);
    }
    if (e == 1)
    {
        return 0;
    }

    scalar eTest, tc;

    // Bracket: e(alpha) decreases with alpha
    scalar lo = 0, hi = 0.1;
    for (label iter = 0; ; ++iter)
    {
        unitImpact(normal, hi, eTest, tc, 1000);
        if (eTest < e)
        {
            break;
        }
        lo = hi;
        hi *= 2;
        if (iter > 20)
        {
            FatalErrorInFunction
                << "no damping coefficient gives restitution " << e
                << exit(FatalError);
        }
    }

    // Bisection
    for (label iter = 0; iter < 48 && hi - lo > 1e-12*hi; ++iter)
    {
        const scalar mid = 0.5*(lo + hi);
        unitImpact(normal, mid, eTest, tc, 2000);
        if (eTest > e)
        {
            lo = mid;
        }
        else
        {
            hi = mid;
        }
    }

    return 0.5*(lo + hi);
}


// ************************************************************************* //
