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

#include "neighbourList.H"
#include "threadBuffers.H"
#include <algorithm>
#include <cstdint>

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

// One pass over the candidates of each query point, in a contiguous block
// of query points per thread, into per-thread buffers that are then copied
// in thread order: the lists are those of a serial build for any thread
// count.  The binned points are read in cell order (a copy made per
// build), so the candidate loops stream memory instead of gathering.
// Storage (buffers, copy, lists) only grows.
void buildLists
(
    const Foam::cellLinkedList& cll,
    const Foam::UList<Foam::point>& points,
    const Foam::UList<Foam::point>& queryPoints,
    const Foam::label nQuery,
    const Foam::scalar radius,
    const bool self,
    Foam::labelList& start,
    Foam::labelList& neighbours,
    Foam::List<Foam::point>& sortedPoints,
    Foam::List<Foam::DynamicList<Foam::label>>& buffers
)
{
    using namespace Foam;

    const scalar rSqr = radius*radius;
    const labelList& sorted = cll.sortedIndices();
    const label nBinned = sorted.size();
    if (sortedPoints.size() < nBinned)
    {
        sortedPoints.setSize(label(1.2*nBinned) + 16);
    }

    const label nThreads = threadBuffers(buffers);

    start.setSize(nQuery + 1);
    start[0] = 0;
    if (!nQuery)
    {
        // Nothing to find (and cll may still hold an earlier binning)
        return;
    }

    #pragma omp parallel num_threads(nThreads)
    {
        label t = 0, nt = 1;
        #ifdef _OPENMP
        t = omp_get_thread_num();
        nt = omp_get_num_threads();
        #endif

        #pragma omp for schedule(static)
        for (label n = 0; n < nBinned; ++n)
        {
            sortedPoints[n] = points[sorted[n]];
        }

        const label q0 = label((int64_t(nQuery)*t)/nt);
        const label q1 = label((int64_t(nQuery)*(t + 1))/nt);
        DynamicList<label>& buf = buffers[t];
        buf.clear();

        for (label i = q0; i < q1; ++i)
        {
            const point& q = queryPoints[i];
            const label n0 = buf.size();
            cll.forAllCandidateRanges
            (
                q,
                [&](const label b, const label e)
                {
                    for (label n = b; n < e; ++n)
                    {
                        if (magSqr(q - sortedPoints[n]) < rSqr)
                        {
                            const label j = sorted[n];
                            if (!self || j != i)
                            {
                                buf.append(j);
                            }
                        }
                    }
                }
            );
            start[i + 1] = buf.size() - n0;
        }

        #pragma omp barrier
        #pragma omp single
        {
            for (label i = 0; i < nQuery; ++i)
            {
                start[i + 1] += start[i];
            }
            if (neighbours.size() < start[nQuery])
            {
                neighbours.setSize(label(1.2*start[nQuery]) + 16);
            }
        }

        std::copy(buf.cbegin(), buf.cend(), neighbours.begin() + start[q0]);
    }
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::neighbourList::neighbourList()
:
    start_(1, Zero),
    neighbours_()
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::neighbourList::build
(
    const cellLinkedList& cll,
    const UList<point>& points,
    const label nQuery,
    const scalar radius
)
{
    buildLists
    (
        cll, points, points, nQuery, radius, true,
        start_, neighbours_, sortedPoints_, buffers_
    );
}


void Foam::neighbourList::buildCross
(
    const cellLinkedList& cll,
    const UList<point>& points,
    const UList<point>& queryPoints,
    const scalar radius
)
{
    buildLists
    (
        cll, points, queryPoints, queryPoints.size(), radius, false,
        start_, neighbours_, sortedPoints_, buffers_
    );
}


// ************************************************************************* //
