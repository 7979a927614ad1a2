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

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

inline Foam::labelVector Foam::cellLinkedList::coords(const point& p) const
{
    labelVector c;
    for (direction d = 0; d < 3; ++d)
    {
        label i = label(std::floor((p[d] - origin_[d])/gridSize_));
        c[d] = (i < 0 ? 0 : (i >= nCells_[d] ? nCells_[d] - 1 : i));
    }
    return c;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

inline Foam::scalar Foam::cellLinkedList::cellSize() const
{
    return cellSize_;
}


inline Foam::scalar Foam::cellLinkedList::gridSize() const
{
    return gridSize_;
}


inline Foam::label Foam::cellLinkedList::nPoints() const
{
    return nPoints_;
}


inline const Foam::labelVector& Foam::cellLinkedList::nCells() const
{
    return nCells_;
}


inline Foam::label Foam::cellLinkedList::cellIndex(const point& p) const
{
    const labelVector c(coords(p));
    return c.x() + nCells_.x()*(c.y() + nCells_.y()*c.z());
}


inline const Foam::labelList& Foam::cellLinkedList::sortedIndices() const
{
    return sorted_;
}


inline const Foam::labelList& Foam::cellLinkedList::cellStart() const
{
    return cellStart_;
}


inline const Foam::labelList& Foam::cellLinkedList::pointCell() const
{
    return pointCell_;
}


template<class Visitor>
inline void Foam::cellLinkedList::forAllCandidateRanges
(
    const point& p,
    Visitor&& f
) const
{
    if (!nPoints_)
    {
        return;
    }

    // Points outside the grid were clamped into its boundary cells, so a
    // query point outside it searches the boundary layer of cells too
    const labelVector c(coords(p));

    const label i0 = max(c.x() - 1, 0), i1 = min(c.x() + 1, nCells_.x() - 1);
    const label j0 = max(c.y() - 1, 0), j1 = min(c.y() + 1, nCells_.y() - 1);
    const label k0 = max(c.z() - 1, 0), k1 = min(c.z() + 1, nCells_.z() - 1);

    for (label k = k0; k <= k1; ++k)
    {
        for (label j = j0; j <= j1; ++j)
        {
            // Cells i0..i1 are contiguous in sorted_: one range
            const label row = nCells_.x()*(j + nCells_.y()*k);
            f(cellStart_[row + i0], cellStart_[row + i1 + 1]);
        }
    }
}


template<class Visitor>
inline void Foam::cellLinkedList::forAllCandidates
(
    const point& p,
    Visitor&& f
) const
{
    forAllCandidateRanges
    (
        p,
        [&](const label begin, const label end)
        {
            for (label n = begin; n < end; ++n)
            {
                f(sorted_[n]);
            }
        }
    );
}


template<class Visitor>
inline void Foam::cellLinkedList::forAllWithin
(
    const UList<point>& points,
    const point& p,
    const scalar radius,
    Visitor&& f
) const
{
    const scalar rSqr = radius*radius;
    forAllCandidates
    (
        p,
        [&](const label j)
        {
            const vector d(p - points[j]);
            const scalar dSqr = magSqr(d);
            if (dSqr < rSqr)
            {
                f(j, d, dSqr);
            }
        }
    );
}


// ************************************************************************* //
