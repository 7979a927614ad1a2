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

#include "pairWindows.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

constexpr Foam::label Foam::pairWindows::maxComponents;


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::label Foam::pairWindows::setup
(
    const label n,
    const label nThreads,
    const sortedCellList& cells,
    const scalar R,
    const label nComp
)
{
    const label nT = max(label(1), min(nThreads, n));

    begin_.setSize(nT + 1);
    windowEnd_.setSize(nT);
    if (acc_.size() < nT*maxComponents)
    {
        acc_.setSize(nT*maxComponents);
    }
    for (label t = 0; t <= nT; ++t)
    {
        begin_[t] = label((int64_t(n)*t)/nT);
    }

    // The pairs of thread t reach at most the cell of its last particle
    // plus m cells in each direction (storage is in cell order, x fastest;
    // binned positions are within the displacement of the current ones)
    const cellLinkedList& grid = cells.grid();
    const labelVector& nc = grid.nCells();
    const label nxy = nc.x()*nc.y();
    const label nCells = nxy*nc.z();
    const label m =
        label((R + cells.maxDisplacement())/grid.gridSize()) + 1;
    const labelList& pointCell = grid.pointCell();
    const labelList& cellStart = grid.cellStart();
    const bool binned = grid.nPoints() == n && pointCell.size() >= n;

    for (label t = 0; t < nT; ++t)
    {
        const label e = begin_[t + 1];
        label end = n;
        if (binned && e > begin_[t])
        {
            const label last = pointCell[e - 1] + m*(1 + nc.x() + nxy) + 1;
            end = max(e, cellStart[min(last, nCells)]);
        }
        windowEnd_[t] = end;

        const label len = end - begin_[t];
        for (label c = 0; c < nComp; ++c)
        {
            scalarField& w = acc_[t*maxComponents + c];
            if (w.size() < len)
            {
                w.setSize(len);
            }
        }
    }

    #pragma omp parallel num_threads(nT) if(nT > 1)
    for (label t = threadIndex(); t < nT; t += threadCount())
    {
        const label len = windowEnd_[t] - begin_[t];
        for (label c = 0; c < nComp; ++c)
        {
            scalar* __restrict__ w = window(t, c);
            for (label k = 0; k < len; ++k)
            {
                w[k] = 0;
            }
        }
    }

    return nT;
}


// ************************************************************************* //
