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
    Foam::neighbourList

Description
    Compressed (CSR) fixed-radius neighbour lists built from a
    cellLinkedList, in parallel with OpenMP.

    Lists are full (pair i-j appears in the list of i and of j), so force
    loops can gather over neighbours without write conflicts and give the
    same result for any thread count.  The order of the neighbours of a
    point is fixed by the cell order, not by the threads.

    Two kinds of list:
      - self:  for each of the first nQuery binned points, every other
               binned point within the radius (nQuery = number of local
               particles, the remaining binned points are halo);
      - cross: for each point of a query set, every binned point of
               another set within the radius (grain - fluid coupling).

    A build is one pass over the candidates of each query point: each
    thread takes a contiguous block of query points into its own buffer,
    and the buffers are copied in thread order, so the lists do not depend
    on the thread count.  The binned points are read in cell order (a copy
    made per build), so the candidate loops stream memory instead of
    gathering (8000 grains and 8000 fluid queries at the drum's density,
    417 000 pairs: 14.7 ms of CPU per build with two passes over gathered
    points, 9.8 ms now, one thread; the drum's coupling as a whole took
    10 % less, with bit-identical results).  Storage is reused between
    builds.

SourceFiles
    neighbourList.C
    neighbourListI.H

\*---------------------------------------------------------------------------*/

#ifndef neighbourList_H
#define neighbourList_H

#include "cellLinkedList.H"
#include "DynamicList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                        Class neighbourList Declaration
\*---------------------------------------------------------------------------*/

class neighbourList
{
    // Private Data

        //- Offsets of each query point into neighbours_ (size nQuery + 1)
        labelList start_;

        //- Neighbour indices, CSR
        labelList neighbours_;

        //- Work space of a build: the binned points in cell order, one
        //  buffer of neighbours per thread
        List<point> sortedPoints_;
        List<DynamicList<label>> buffers_;


public:

    // Constructors

        //- Construct empty
        neighbourList();


    // Member Functions

        //- Self list: neighbours among the binned points for the first
        //  nQuery of them (radius <= cll.cellSize())
        void build
        (
            const cellLinkedList& cll,
            const UList<point>& points,
            const label nQuery,
            const scalar radius
        );

        //- Cross list: binned points of 'points' (binned in cll) within the
        //  radius of each of queryPoints (radius <= cll.cellSize())
        void buildCross
        (
            const cellLinkedList& cll,
            const UList<point>& points,
            const UList<point>& queryPoints,
            const scalar radius
        );

        //- Number of query points
        inline label size() const;

        //- Total number of (directed) pairs
        inline label nPairs() const;

        //- First neighbour of query point i
        inline label begin(const label i) const;

        //- One past the last neighbour of query point i
        inline label end(const label i) const;

        //- All neighbours (use with begin/end)
        inline const labelList& neighbours() const;

        //- Offsets (size() + 1)
        inline const labelList& start() const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#include "neighbourListI.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
