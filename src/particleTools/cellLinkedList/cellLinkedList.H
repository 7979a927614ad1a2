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
    Foam::cellLinkedList

Description
    Uniform-grid binning of points for O(N) fixed-radius neighbour search.

    Points are binned into cubic cells of edge cellSize (normally the
    interaction radius, 2h for SPH) by a counting sort, so a build costs
    O(N) and a query visits only the 27 cells around a point.  The points
    handed to build() are the local particles followed by any halo
    particles owned by another processor; the list does not distinguish
    them, the caller does (indices >= nLocal are halo).

    sortedIndices() gives the cell-ordered permutation: storing particle
    data in that order puts neighbours close in memory.

    Points outside the bounding box of the previous build are not an
    error: build() recomputes the box each time.

SourceFiles
    cellLinkedList.C
    cellLinkedListI.H

\*---------------------------------------------------------------------------*/

#ifndef cellLinkedList_H
#define cellLinkedList_H

#include "pointField.H"
#include "labelList.H"
#include "boundBox.H"
#include "labelVector.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                       Class cellLinkedList Declaration
\*---------------------------------------------------------------------------*/

class cellLinkedList
{
    // Private Data

        //- Requested cell edge length (the search radius)
        scalar cellSize_;

        //- Grid spacing actually used (>= cellSize_, larger only when the
        //  points are so spread that the cell count had to be capped)
        scalar gridSize_;

        //- Lower corner of the grid
        point origin_;

        //- Number of cells in each direction
        labelVector nCells_;

        //- Offsets into sorted_ of each cell (size nCells + 1)
        labelList cellStart_;

        //- Point indices sorted by cell
        labelList sorted_;

        //- Cell of each point
        labelList pointCell_;

        //- Work space of the counting sort
        labelList fill_;

        //- Number of points binned
        label nPoints_;


    // Private Member Functions

        //- Cell coordinate of a point, clamped to the grid
        inline labelVector coords(const point& p) const;


public:

    // Constructors

        //- Construct for a cell size (> 0)
        explicit cellLinkedList(const scalar cellSize);


    // Member Functions

        //- Bin the points: O(N).  Storage is reused between builds.
        void build(const UList<point>& points);

        //- Change the cell size (takes effect at the next build)
        void setCellSize(const scalar cellSize);

        //- Requested cell edge length
        inline scalar cellSize() const;

        //- Grid spacing of the last build (>= cellSize())
        inline scalar gridSize() const;

        //- Number of points binned by the last build
        inline label nPoints() const;

        //- Number of cells in each direction
        inline const labelVector& nCells() const;

        //- Linear cell index of a point (clamped to the grid)
        inline label cellIndex(const point& p) const;

        //- Point indices in cell order
        inline const labelList& sortedIndices() const;

        //- Offsets of each cell into sortedIndices() (size nCells + 1)
        inline const labelList& cellStart() const;

        //- Cell of each binned point
        inline const labelList& pointCell() const;

        //- Call f(j) for every binned point j in the 27 cells around p.
        //  The candidates are a superset of the points within cellSize of
        //  p; the caller tests the distance.  Cells are visited in a fixed
        //  order, points in index order within a cell.
        template<class Visitor>
        inline void forAllCandidates(const point& p, Visitor&& f) const;

        //- The same candidates as ranges of sortedIndices(): f(begin, end)
        //  for each row of cells around p (the points sortedIndices()[n],
        //  begin <= n < end), in the order of forAllCandidates
        template<class Visitor>
        inline void forAllCandidateRanges(const point& p, Visitor&& f) const;

        //- Call f(j, d, dSqr) for every binned point j with
        //  |points[j] - p| < radius (radius <= cellSize), where
        //  d = p - points[j]
        template<class Visitor>
        inline void forAllWithin
        (
            const UList<point>& points,
            const point& p,
            const scalar radius,
            Visitor&& f
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#include "cellLinkedListI.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
