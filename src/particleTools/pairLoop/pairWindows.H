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

Class
    Foam::pairWindows

Description
    The thread-private accumulators of a symmetric pair loop over a
    sortedCellList: each pair is evaluated once, from the particle with
    the lower index, and both particles are updated.  The particles are
    split into one contiguous block per thread; thread t adds into its own
    window of accumulators, [begin(t), windowEnd(t)), which covers its
    particles and every partner they can reach (storage is in cell order,
    x fastest, so a block's partners end a few cell layers after its last
    particle).  The windows are summed in thread order (sum()).

    So a loop repeats exactly for a given thread count, and runs on
    different thread counts differ at round-off only (the contributions
    of pairs across two blocks are added in another order).  No atomics,
    no locks, no per-pair memory.

    Usage, for a loop of nComp accumulated components:
    \verbatim
        const label nT = windows.setup(n, nThreads, cells, R, nComp);
        #pragma omp parallel num_threads(nT) if(nT > 1)
        for (label t = threadIndex(); t < nT; t += threadCount())
        {
            scalar* acc = windows.window(t, 0);
            for (label i = windows.begin(t); i < windows.begin(t + 1); ++i)
            {   ... acc[j - windows.begin(t)] += ... }
        }
        ... windows.sum(nT, c, i) ...
    \endverbatim

SourceFiles
    pairWindows.C
    pairWindowsI.H

\*---------------------------------------------------------------------------*/

#ifndef pairWindows_H
#define pairWindows_H

#include "sortedCellList.H"
#include "scalarField.H"
#include "labelList.H"

#ifdef _OPENMP
    #include <omp.h>
#endif

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                         Class pairWindows Declaration
\*---------------------------------------------------------------------------*/

class pairWindows
{
public:

    //- Most accumulated components of one loop
    static constexpr label maxComponents = 12;


private:

    // Private Data

        //- First particle of each thread (size nThreads + 1)
        labelList begin_;

        //- End of each thread's window (the last index its pairs reach)
        labelList windowEnd_;

        //- Windows, [thread*maxComponents + component]
        List<scalarField> acc_;


public:

    // Constructors

        //- Construct empty
        pairWindows() = default;


    // Member Functions

        //- Partition n particles over at most nThreads threads for a loop
        //  of search radius R (without the displacement since the
        //  binning) and zero nComp components of each window; returns the
        //  number of threads
        label setup
        (
            const label n,
            const label nThreads,
            const sortedCellList& cells,
            const scalar R,
            const label nComp
        );

        //- First particle of thread t (begin(nT) = n)
        inline label begin(const label t) const;

        //- Component c of thread t's window, indexed by particle minus
        //  begin(t)
        inline scalar* window(const label t, const label c);

        //- Sum over the nT windows of component c at particle i
        inline scalar sum(const label nT, const label c, const label i)
            const;

        //- OpenMP thread number and team size (0 and 1 without OpenMP)
        static inline label threadIndex();
        static inline label threadCount();
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#include "pairWindowsI.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
