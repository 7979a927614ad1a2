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

#include "cellLinkedList.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::cellLinkedList::cellLinkedList(const scalar cellSize)
:
    cellSize_(cellSize),
    gridSize_(cellSize),
    origin_(Zero),
    nCells_(1, 1, 1),
    cellStart_(2, Zero),
    sorted_(),
    pointCell_(),
    fill_(),
    nPoints_(0)
{
    if (!(cellSize_ > 0))
    {
        FatalErrorInFunction
            << "cell size must be > 0, got " << cellSize_
            << exit(FatalError);
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::cellLinkedList::setCellSize(const scalar cellSize)
{
    if (!(cellSize > 0))
    {
        FatalErrorInFunction
            << "cell size must be > 0, got " << cellSize
            << exit(FatalError);
    }
    cellSize_ = cellSize;
}


void Foam::cellLinkedList::build(const UList<point>& points)
{
    nPoints_ = points.size();

    if (!nPoints_)
    {
        nCells_ = labelVector(1, 1, 1);
        cellStart_.setSize(2);
        cellStart_ = 0;
        sorted_.clear();
        pointCell_.clear();
        return;
    }

    // Bounding box (serial min/max: cheap next to any force loop)
    point lo(points[0]), hi(points[0]);
    for (const point& p : points)
    {
        lo = min(lo, p);
        hi = max(hi, p);
    }

    // Cells of at least cellSize_; a far-flung point must not make the grid
    // explode, so the cell count is capped at a few per point (the cells
    // grow, the search stays exact because candidates remain a superset)
    const label maxCells = max(label(64), 8*nPoints_);
    scalar size = cellSize_;
    for (;;)
    {
        scalar total = 1;
        for (direction d = 0; d < 3; ++d)
        {
            total *= scalar(label((hi[d] - lo[d])/size) + 1);
        }
        if (total <= maxCells)
        {
            break;
        }
        size *= 1.25;
    }

    origin_ = lo;
    gridSize_ = size;
    for (direction d = 0; d < 3; ++d)
    {
        nCells_[d] = label((hi[d] - lo[d])/size) + 1;
    }
    const label nTotal = nCells_.x()*nCells_.y()*nCells_.z();

    cellStart_.setSize(nTotal + 1);
    cellStart_ = 0;
    pointCell_.setSize(nPoints_);
    sorted_.setSize(nPoints_);

    // Counting sort by linear cell index: stable, so the order within a
    // cell is the index order whatever the thread count
    forAll(points, i)
    {
        const label c = cellIndex(points[i]);
        pointCell_[i] = c;
        ++cellStart_[c + 1];
    }
    for (label c = 0; c < nTotal; ++c)
    {
        cellStart_[c + 1] += cellStart_[c];
    }

    fill_.setSize(nTotal);
    for (label c = 0; c < nTotal; ++c)
    {
        fill_[c] = cellStart_[c];
    }
    forAll(points, i)
    {
        sorted_[fill_[pointCell_[i]]++] = i;
    }
}


// ************************************************************************* //
