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
    Foam::sortedCellList

Description
    The neighbour infrastructure of a cloud whose storage is kept in cell
    order: a cellLinkedList of cells as large as the stencil's radius,
    storage reordered by cell (x fastest) and by x within each cell, so
    that every row of cells is one contiguous index range sorted by the
    binned x.  A particle's stencil is then a short list of index ranges,
    each row cut to the chord of the search sphere (cellRanges): the pair
    loops over them are unit-stride and vectorise.

    Verlet idea without a list: the cells are rebuilt only when the
    particles have moved further than a skin since the last binning; the
    search radius of the loops includes the displacement since
    (maxDisplacement()).  Nothing here knows the physics: the cloud owns
    the fields, selects what leaves, and permutes its fields by order().

    Halo particles (a later domain decomposition) are stored after the
    local ones and binned with them: only this class and pairWindows see
    them.

    A rebuild, as the cloud drives it:
    \verbatim
        const labelList& sorted = cells.bin(x);   // cell order of x
        labelList& order = cells.order();         // keep, in that order
        ...                                       // cloud selects
        cells.sortByX(x, n);                      // by x within cells
        permute the fields by order
        if (cells.rebin(x)) permute the fields by order once more
        cells.finish(x);
    \endverbatim

SourceFiles
    sortedCellList.C
    sortedCellListI.H

\*---------------------------------------------------------------------------*/

#ifndef sortedCellList_H
#define sortedCellList_H

#include "cellLinkedList.H"
#include "scalarField.H"
#include "pointField.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                       Class sortedCellList Declaration
\*---------------------------------------------------------------------------*/

class sortedCellList
{
public:

    //- Most index ranges of one stencil: (2 R/gs + 2)^2 rows with
    //  gs >= 0.1 R, so 484 while the displacement stays below the skin
    //  (beyond: one range of all storage)
    static constexpr label maxRanges = 512;

    //- Doubles per SIMD vector of the including translation unit (the
    //  libraries with pair loops are built with -march=native)
    #if defined(__AVX512F__)
    static constexpr label simdLanes = 8;
    #elif defined(__AVX__)
    static constexpr label simdLanes = 4;
    #else
    static constexpr label simdLanes = 2;
    #endif


private:

    // Private Data

        //- The cells
        cellLinkedList grid_;

        //- Lower corner of the binned points (the grid's origin)
        point origin_;

        //- x of each particle when it was binned
        scalarField binnedX_;

        //- Bound on the displacement of any particle since the binning
        scalar maxDisp_;

        //- Rebuild when maxDisp_ exceeds the skin
        scalar skin_;

        //- Storage matches the binning (false after particles were added)
        bool valid_;

        //- The grid was built before the last permutation
        bool stale_;

        //- New order of the particles (during rebuilds only)
        labelList order_;


public:

    // Constructors

        //- Construct for a cell size and a skin
        sortedCellList(const scalar cellSize, const scalar skin);


    // Member Functions

        //- Set the cell size and the skin (take effect at the next bin)
        void reset(const scalar cellSize, const scalar skin);

        // Rebuild

            //- Bin the points; returns their indices in cell order
            const labelList& bin(const UList<point>& x);

            //- Work list of the new order: the cloud fills [0, n)
            inline labelList& order();

            //- Sort order()[0..n) by x within each cell of the binning
            //  (then by index: a deterministic order)
            void sortByX(const UList<point>& x, const label n);

            //- Bin the permuted points again.  A removal can move the
            //  lower corner of the points, and with it the cells: then
            //  order() holds the new order (sorted) and true is returned,
            //  and the cloud permutes once more
            bool rebin(const UList<point>& x);

            //- The points are in storage order: bin them if rebin asked
            //  for a permutation, keep their binned x and the origin,
            //  reset the displacement
            void finish(const UList<point>& x);


        // Displacement since the binning

            //- Add the largest displacement of a drift
            inline void addDisplacement(const scalar d);

            //- Bound on the displacement since the binning
            inline scalar maxDisplacement() const;

            //- Particles were added: rebuild at the next check
            inline void invalidate();

            //- Moved beyond the skin (or invalidated)?
            inline bool needsRebuild() const;


        // Access

            //- The cells
            inline const cellLinkedList& grid() const;

            //- Does storage match the binning of n particles?
            inline bool valid(const label n) const;


        // Stencils

            //- The index ranges [begin[r], end[r]) of the cells that may
            //  hold a particle within R of p (R includes the displacement
            //  since the binning), skipping the rows (j, k) before
            //  firstRow = j + ny k and the indices before firstIndex;
            //  returns their number (at most maxRanges).  The ranges are
            //  widened to whole SIMD vectors with particles beyond R
            //  where the cells allow, so loops run no scalar remainder
            inline label cellRanges
            (
                const point& p,
                const scalar R,
                const label firstRow,
                const label firstIndex,
                label* __restrict__ begin,
                label* __restrict__ end
            ) const;

            //- The ranges from the row of particle i's cell on, clipped to
            //  the indices after i: the partners of i in a loop that takes
            //  each pair once
            inline label partnerRanges
            (
                const label i,
                const point& p,
                const scalar R,
                label* __restrict__ begin,
                label* __restrict__ end
            ) const;

            //- First row of cells that can hold a partner after particle i
            //  (the row of its binned cell; 0 if storage does not match)
            inline label firstPartnerRow(const label i) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#include "sortedCellListI.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
