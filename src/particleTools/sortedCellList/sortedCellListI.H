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

inline Foam::labelList& Foam::sortedCellList::order()
{
    return order_;
}


inline void Foam::sortedCellList::addDisplacement(const scalar d)
{
    maxDisp_ += d;
}


inline Foam::scalar Foam::sortedCellList::maxDisplacement() const
{
    return maxDisp_;
}


inline void Foam::sortedCellList::invalidate()
{
    maxDisp_ = GREAT;
    valid_ = false;
}


inline bool Foam::sortedCellList::needsRebuild() const
{
    return maxDisp_ > skin_;
}


inline const Foam::cellLinkedList& Foam::sortedCellList::grid() const
{
    return grid_;
}


inline bool Foam::sortedCellList::valid(const label n) const
{
    return valid_ && grid_.nPoints() == n;
}


inline Foam::label Foam::sortedCellList::cellRanges
(
    const point& p,
    const scalar R,
    const label firstRow,
    const label firstIndex,
    label* __restrict__ begin,
    label* __restrict__ end
) const
{
    const labelVector& nc = grid_.nCells();
    const labelList& cellStart = grid_.cellStart();
    const scalar gs = grid_.gridSize();
    const scalar invGs = 1/gs;
    const scalar R2 = R*R;

    // Rows sorted by the binned x
    const bool trim = valid_ && binnedX_.size() == grid_.nPoints();
    const scalar* __restrict__ bx = binnedX_.cdata();

    // Cell of a coordinate relative to the origin, clamped to the grid
    // (a NaN, from a particle gone bad, maps to cell 0: the sweep stays
    // in bounds and the state check names the particle)
    auto cellOf = [invGs](const scalar v, const label nMax)
    {
        const scalar c = std::floor(v*invGs);
        return c >= 0 ? (c < nMax ? label(c) : nMax - 1) : label(0);
    };

    const vector rel(p - origin_);

    const label k0 = cellOf(rel.z() - R, nc.z());
    const label k1 = cellOf(rel.z() + R, nc.z());
    const label j0 = cellOf(rel.y() - R, nc.y());
    const label j1 = cellOf(rel.y() + R, nc.y());

    if ((j1 - j0 + 1)*(k1 - k0 + 1) > maxRanges)
    {
        // Only after a particle moved far in one step (maxDisp_ huge):
        // all of storage is a superset of the stencil, slow but exact
        begin[0] = firstIndex;
        end[0] = grid_.nPoints();
        return begin[0] < end[0] ? 1 : 0;
    }

    // Rows (j, k) before firstRow = j + ny k are skipped
    const label kFirst = firstRow/nc.y();
    const label jFirst = firstRow - kFirst*nc.y();

    label nr = 0;
    for (label k = max(k0, kFirst); k <= k1; ++k)
    {
        // Distance from p to the slab of cell layer k
        const scalar zLo = k*gs - rel.z();
        const scalar dz = max(max(zLo, -zLo - gs), scalar(0));
        const scalar remZ = R2 - dz*dz;
        if (remZ < 0)
        {
            continue;
        }

        for (label j = (k == kFirst ? max(j0, jFirst) : j0); j <= j1; ++j)
        {
            const scalar yLo = j*gs - rel.y();
            const scalar dy = max(max(yLo, -yLo - gs), scalar(0));
            const scalar rem = remZ - dy*dy;
            if (rem < 0)
            {
                continue;
            }

            // Only the cells of the row that the sphere's chord reaches
            const scalar rx = std::sqrt(rem);
            const label i0 = cellOf(rel.x() - rx, nc.x());
            const label i1 = cellOf(rel.x() + rx, nc.x());
            const label row = nc.x()*(j + nc.y()*k);

            const label rowBegin = max(cellStart[row + i0], firstIndex);
            const label rowEnd = cellStart[row + i1 + 1];
            label b = rowBegin;
            label e = rowEnd;
            if (trim && b < e)
            {
                // and of those only the particles within the chord: a
                // partner within R of p was binned within rx of p.x()
                b = std::lower_bound(bx + b, bx + e, p.x() - rx) - bx;
                e = std::upper_bound(bx + b, bx + e, p.x() + rx) - bx;

                // Widened to whole SIMD vectors where these cells allow:
                // the particles added were binned beyond the chord, so
                // they are beyond the support and their terms exact zeros
                if (b < e)
                {
                    const label missing =
                        (simdLanes - (e - b) % simdLanes) % simdLanes;
                    const label e1 = min(e + missing, rowEnd);
                    b = max(b - (missing - (e1 - e)), rowBegin);
                    e = e1;
                }
            }
            if (b < e)
            {
                begin[nr] = b;
                end[nr] = e;
                ++nr;
            }
        }
    }

    return nr;
}


inline Foam::label Foam::sortedCellList::partnerRanges
(
    const label i,
    const point& p,
    const scalar R,
    label* __restrict__ begin,
    label* __restrict__ end
) const
{
    return cellRanges(p, R, firstPartnerRow(i), i + 1, begin, end);
}


inline Foam::label Foam::sortedCellList::firstPartnerRow(const label i) const
{
    return valid_ ? grid_.pointCell()[i]/grid_.nCells().x() : 0;
}


// ************************************************************************* //
