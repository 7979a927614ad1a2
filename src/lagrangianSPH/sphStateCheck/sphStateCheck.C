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

#include "sphStateCheck.H"
#include "Pair.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::sphStateCheck::sphStateCheck(const dictionary& dict)
:
    min_(0.5),
    max_(2)
{
    const Pair<scalar> range
    (
        dict.lookupOrDefault<Pair<scalar>>("densityRange", Pair<scalar>(0.5, 2))
    );
    min_ = range.first();
    max_ = range.second();
    if (!(min_ > 0) || !(max_ > min_))
    {
        FatalIOErrorInFunction(dict)
            << "entry 'densityRange' needs 0 < min < max, got " << range
            << exit(FatalIOError);
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::label Foam::sphStateCheck::firstBadAtStart
(
    const UList<point>& x,
    const UList<vector>& U,
    const UList<scalar>& rhoBar,
    const UList<scalar>& eps,
    const UList<vector>& fInt,
    const scalar rho0,
    const bool parallel
) const
{
    const label n = x.size();
    label bad = labelMax;

    #pragma omp parallel for schedule(static) if(parallel) reduction(min:bad)
    for (label i = 0; i < n; ++i)
    {
        const scalar ratio = rhoBar[i]/(eps[i]*rho0);
        if
        (
            !std::isfinite
            (
                ratio + magSqr(U[i]) + magSqr(x[i]) + magSqr(fInt[i])
            )
         || !(eps[i] > 0 && eps[i] <= 1)
         || ratio < min_
         || ratio > max_
        )
        {
            bad = Foam::min(bad, i);
        }
    }

    return bad == labelMax ? -1 : bad;
}


Foam::label Foam::sphStateCheck::firstBadAfterStep
(
    const UList<point>& x,
    const UList<vector>& U,
    const UList<scalar>& rhoBar,
    const UList<scalar>& eps,
    const scalar* ax,
    const scalar* ay,
    const scalar* az,
    const UList<vector>& xsph,
    const scalar dtHalf,
    const scalar rho0,
    const bool parallel
) const
{
    const label n = x.size();

    // A particle whose own state went bad is named before the neighbours
    // it contaminated through the pair sums
    label badState = labelMax;
    label badNew = labelMax;

    #pragma omp parallel for schedule(static) if(parallel) \
        reduction(min:badState) reduction(min:badNew)
    for (label i = 0; i < n; ++i)
    {
        const scalar ratio = rhoBar[i]/(eps[i]*rho0);
        if
        (
            !std::isfinite(ratio)
         || !std::isfinite(magSqr(U[i]) + magSqr(x[i]))
        )
        {
            badState = Foam::min(badState, i);
        }

        if
        (
            !std::isfinite
            (
                magSqr(U[i] + dtHalf*vector(ax[i], ay[i], az[i]))
              + magSqr(xsph[i])
            )
         || ratio < min_
         || ratio > max_
        )
        {
            badNew = Foam::min(badNew, i);
        }
    }

    if (badState != labelMax)
    {
        return badState;
    }
    return badNew == labelMax ? -1 : badNew;
}


// ************************************************************************* //
