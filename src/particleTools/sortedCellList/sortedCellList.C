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

#include "sortedCellList.H"
#include <algorithm>

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

constexpr Foam::label Foam::sortedCellList::maxRanges;


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::sortedCellList::sortedCellList(const scalar cellSize, const scalar skin)
:
    grid_(cellSize),
    origin_(Zero),
    binnedX_(),
    maxDisp_(0),
    skin_(skin),
    valid_(false),
    stale_(false),
    order_()
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::sortedCellList::reset(const scalar cellSize, const scalar skin)
{
    grid_.setCellSize(cellSize);
    skin_ = skin;
}


const Foam::labelList& Foam::sortedCellList::bin(const UList<point>& x)
{
    valid_ = false;
    order_.setSize(x.size());
    grid_.build(x);
    return grid_.sortedIndices();
}


void Foam::sortedCellList::sortByX(const UList<point>& x, const label n)
{
    const labelList& pointCell = grid_.pointCell();

    label k0 = 0;
    while (k0 < n)
    {
        const label c = pointCell[order_[k0]];
        label k1 = k0 + 1;
        while (k1 < n && pointCell[order_[k1]] == c)
        {
            ++k1;
        }
        std::sort
        (
            order_.begin() + k0,
            order_.begin() + k1,
            [&x](const label a, const label b)
            {
                const scalar xa = x[a].x();
                const scalar xb = x[b].x();
                return xa < xb || (xa == xb && a < b);
            }
        );
        k0 = k1;
    }
}


bool Foam::sortedCellList::rebin(const UList<point>& x)
{
    // Storage is in cell order: the grid of the reordered points has
    // sortedIndices() = identity, unless the cells moved
    const label n = x.size();
    grid_.build(x);
    const labelList& sorted = grid_.sortedIndices();
    bool identity = true;
    for (label k = 0; k < n && identity; ++k)
    {
        identity = sorted[k] == k;
    }
    if (identity)
    {
        return false;
    }

    // The same points give the same grid: bin once more after permuting
    order_.setSize(n);
    for (label k = 0; k < n; ++k)
    {
        order_[k] = sorted[k];
    }
    sortByX(x, n);
    stale_ = true;
    return true;
}


void Foam::sortedCellList::finish(const UList<point>& x)
{
    const label n = x.size();
    if (stale_ || grid_.nPoints() != n)
    {
        grid_.build(x);
        stale_ = false;
    }

    binnedX_.setSize(n);
    for (label k = 0; k < n; ++k)
    {
        binnedX_[k] = x[k].x();
    }

    if (n)
    {
        origin_ = x[0];
        for (const point& p : x)
        {
            origin_ = min(origin_, p);
        }

        // The stencil relies on the grid's layout (origin at the lower
        // corner of the points, x fastest)
        const scalar gs = grid_.gridSize();
        const labelVector& nc = grid_.nCells();
        const point probe(origin_ + 0.5*gs*vector(1, 1, 1));
        const label expect =
            (nc.x() > 1 ? 1 : 0)
          + (nc.y() > 1 ? nc.x() : 0)
          + (nc.z() > 1 ? nc.x()*nc.y() : 0);
        const point probe2
        (
            probe
          + gs*vector(nc.x() > 1, nc.y() > 1, nc.z() > 1)
        );
        if (grid_.cellIndex(probe) != 0 || grid_.cellIndex(probe2) != expect)
        {
            FatalErrorInFunction
                << "unexpected cellLinkedList layout: the stencil needs the"
                << " grid origin at the lower corner of the points"
                << abort(FatalError);
        }
    }

    order_.clear();
    maxDisp_ = 0;
    valid_ = true;
}


// ************************************************************************* //
