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
    Foam::demNeighbourLists

Description
    Verlet lists of the grains: for each grain the other grains within the
    cutoff
        r_c = (1 + s) d_max,
    s the skin factor and d_max the largest diameter, sorted by their
    global ids (the contacts are summed in that order, so that the forces
    do not depend on the storage order or on when the lists were rebuilt),
    and the wall triangles within d/2 + s d_max of it (Verlet lists of
    triangles, grouped by wall and sorted by triangle).

    The lists stay valid while no grain has moved more than half the skin,
    in space or relative to a moving wall's body frame (movedTooFar()).
    Built with a cellLinkedList of cells r_c (full lists, gathered per
    grain: thread-count independent); cellOrder() gives the permutation that
    stores the grains cell by cell before a build.

Usage
    In constant/demProperties:
    \table
        Property      | Description                        | Required | Default
        neighbourSkin | skin s, times the largest diameter | no       | 0.25
    \endtable

SourceFiles
    demNeighbourLists.C
    demNeighbourListsI.H

\*---------------------------------------------------------------------------*/

#ifndef demNeighbourLists_H
#define demNeighbourLists_H

#include "cellLinkedList.H"
#include "neighbourList.H"
#include "wallList.H"
#include "DynamicField.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                      Class demNeighbourLists Declaration
\*---------------------------------------------------------------------------*/

class demNeighbourLists
{
    // Private Data

        //- Walls
        const wallList& walls_;

        //- Skin as a fraction of the largest diameter
        scalar skinFactor_;

        //- Search radius of the current lists
        scalar cutoff_;

        //- Number of builds
        label nBuilds_;

        //- Grains binned by cell
        cellLinkedList cll_;

        //- Pair search
        neighbourList nl_;

        //- Neighbours of each grain, sorted by global id (CSR)
        labelList start_;
        labelList nbr_;

        //- Positions at the last build
        pointField x0_;


        // Wall candidates

            //- Offsets into wallCandWall_/wallCandFace_ (size + 1)
            labelList wallCandStart_;

            //- Wall and triangle of each candidate, grouped by wall and
            //  sorted by triangle within a wall
            DynamicList<label> wallCandWall_;
            DynamicList<label> wallCandFace_;

            //- Body-frame position of each grain for each moving wall at
            //  the last build (grain-major)
            DynamicField<point> xBody0_;

            //- Indices of the moving walls
            labelList movingWalls_;


    // Private Member Functions

        //- Skin of the current lists
        inline scalar skin() const;

        //- Build the wall candidates of every grain
        void buildWallCandidates
        (
            const UList<point>& x,
            const UList<scalar>& d,
            const scalar fraction
        );


public:

    // Constructors

        //- Construct from constant/demProperties and the walls
        demNeighbourLists(const dictionary& dict, const wallList& walls);

        //- No copy construct
        demNeighbourLists(const demNeighbourLists&) = delete;

        //- No copy assignment
        void operator=(const demNeighbourLists&) = delete;


    // Member Functions

        //- Are the lists built for n grains
        inline bool valid(const label n) const;

        //- Has the grain at x (index i) moved more than half the skin
        //  since the last build, in space or relative to a moving wall
        //  placed at this fraction of the step?
        inline bool movedTooFar
        (
            const label i,
            const point& x,
            const scalar fraction
        ) const;

        //- Set the cutoff for grains of diameters d
        void setCutoff(const UList<scalar>& d);

        //- Cell-ordered permutation of the points x (after setCutoff)
        const labelList& cellOrder(const UList<point>& x);

        //- Build the lists of the grains (positions x, diameters d, global
        //  ids), the walls placed at this fraction of the step
        void build
        (
            const UList<point>& x,
            const UList<scalar>& d,
            const labelUList& ids,
            const scalar fraction,
            const bool parallel
        );


        // Access

            //- Row offsets and neighbours (CSR)
            inline const labelList& start() const;
            inline const labelList& neighbours() const;

            //- Wall candidates: offsets, wall and triangle of each
            inline const labelList& wallCandidateStart() const;
            inline const labelUList& wallCandidateWall() const;
            inline const labelUList& wallCandidateFace() const;

            //- Number of builds so far
            inline label nBuilds() const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#include "demNeighbourListsI.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
