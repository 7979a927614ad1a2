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
    Foam::particleRegions::triSurfaceRegion

Description
    The volume enclosed by a closed triangulated surface (STL, OBJ, ... any
    format triSurface reads), found with triSurfaceSearch::calcInside.
    A relative file name is looked up in constant/triSurface/.  A surface
    with a degenerate facet, an open edge (used by one facet) or a
    non-manifold edge is refused with a FatalIOError giving the file, the
    region and the counts (surfaceChecks).

Usage
    \verbatim
    heap
    {
        type    triSurface;
        file    "heap.stl";     // constant/triSurface/heap.stl
        scale   0.001;          // optional, mm -> m (default 1)
    }
    \endverbatim

SourceFiles
    triSurfaceRegion.C

\*---------------------------------------------------------------------------*/

#ifndef particleRegions_triSurfaceRegion_H
#define particleRegions_triSurfaceRegion_H

#include "particleRegion.H"
#include "triSurface.H"
#include "triSurfaceSearch.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace particleRegions
{

/*---------------------------------------------------------------------------*\
                      Class triSurfaceRegion Declaration
\*---------------------------------------------------------------------------*/

class triSurfaceRegion
:
    public particleRegion
{
    // Private Data

        //- Full name of the surface file
        const fileName file_;

        //- The surface
        const triSurface surf_;

        //- Search engine of the surface (holds a reference to surf_)
        const triSurfaceSearch search_;


    // Private Member Functions

        //- The full file name of the 'file' entry
        static fileName surfaceFile
        (
            const dictionary& dict,
            const Time& runTime
        );


public:

    //- Runtime type information
    TypeName("triSurface");


    // Constructors

        //- Construct from dictionary
        triSurfaceRegion(const dictionary& dict, const Time& runTime);


    //- Destructor
    virtual ~triSurfaceRegion() = default;


    // Member Functions

        //- Is the point inside the surface?
        virtual bool inside(const point& p) const;

        //- Batch inside test (one octree walk per point)
        virtual boolList inside(const pointField& points) const;

        //- Bounding box of the surface
        virtual boundBox bounds() const;

        //- Enclosed volume (divergence theorem over the triangles)
        virtual scalar volume() const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace particleRegions
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
