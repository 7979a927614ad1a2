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

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

// Two passes over the same candidates (count, then fill) keep the build
// allocation-free and the order independent of the threads
template<class Test>
void buildLists
(
    const Foam::cellLinkedList& cll,
    const Foam::UList<Foam::point>& queryPoints,
    const Foam::label nQuery,
    Foam::labelList& start,
    Foam::labelList& neighbours,
    const Test& accept
)
{
    using namespace Foam;

    start.setSize(nQuery + 1);
    start[0] = 0;

    #pragma omp parallel for schedule(static)
    for (label i = 0; i < nQuery; ++i)
    {
        label n = 0;
        cll.forAllCandidates
        (
            queryPoints[i],
            [&](const label j) { if (accept(i, j)) { ++n; } }
        );
        start[i + 1] = n;
    }

    for (label i = 0; i < nQuery; ++i)
    {
        start[i + 1] += start[i];
    }

    // Grow only: a shrinking cloud keeps its storage
    if (neighbours.size() < start[nQuery])
    {
        neighbours.setSize(label(1.2*start[nQuery]) + 16);
    }

    #pragma omp parallel for schedule(static)
    for (label i = 0; i < nQuery; ++i)
    {
        label n = start[i];
        cll.forAllCandidates
        (
            queryPoints[i],
            [&](const label j) { if (accept(i, j)) { neighbours[n++] = j; } }
        );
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
    const scalar rSqr = radius*radius;

    buildLists
    (
        cll,
        points,
        nQuery,
        start_,
        neighbours_,
        [&](const label i, const label j)
        {
            return i != j && magSqr(points[i] - points[j]) < rSqr;
        }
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
    const scalar rSqr = radius*radius;

    buildLists
    (
        cll,
        queryPoints,
        queryPoints.size(),
        start_,
        neighbours_,
        [&](const label i, const label j)
        {
            return magSqr(queryPoints[i] - points[j]) < rSqr;
        }
    );
}


// ************************************************************************* //
