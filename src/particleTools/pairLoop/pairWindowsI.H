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

// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

inline Foam::label Foam::pairWindows::begin(const label t) const
{
    return begin_[t];
}


inline Foam::scalar* Foam::pairWindows::window(const label t, const label c)
{
    return acc_[t*maxComponents + c].data();
}


inline Foam::scalar Foam::pairWindows::sum
(
    const label nT,
    const label c,
    const label i
) const
{
    scalar s = 0;
    for (label t = 0; t < nT && begin_[t] <= i; ++t)
    {
        if (i < windowEnd_[t])
        {
            s += acc_[t*maxComponents + c][i - begin_[t]];
        }
    }
    return s;
}


inline Foam::label Foam::pairWindows::threadIndex()
{
    #ifdef _OPENMP
    return omp_get_thread_num();
    #else
    return 0;
    #endif
}


inline Foam::label Foam::pairWindows::threadCount()
{
    #ifdef _OPENMP
    return omp_get_num_threads();
    #else
    return 1;
    #endif
}


// ************************************************************************* //
