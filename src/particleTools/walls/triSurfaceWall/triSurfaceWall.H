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
    Foam::triSurfaceWall

Description
    One rigid wall made of an STL triangle surface, optionally moving with
    an OpenFOAM solidBodyMotionFunction, optionally removed at a given time.
    A wall may be open (a floor, a chute), but a degenerate facet (zero
    area or collinear vertices: no normal) is refused with a FatalIOError
    naming the file, the facet index and the reason (surfaceChecks.H says
    why it is not dropped).

    The surface and its search grid stay in the body frame (the position
    at t = 0) and are never rebuilt: a query point is mapped into the body
    frame with the inverse of the current transformation, the closest
    points are found there and mapped back.

    Contacts: every triangle closer than the sphere radius gives its
    closest point and the feature it lies on (face, edge, vertex).  Where
    triangles meet, an edge or vertex closest point that belongs to a
    triangle whose face is also touched is dropped, and an edge or vertex
    reached from several triangles is reported once, so a sphere over a
    shared edge or vertex feels the wall once.

    Velocity: the motion over the last step (previous to current
    transformation) is written as a screw (Chasles): rotation by theta
    about an axis plus a shift along it.  The wall velocity field is then
    U(x) = omega ^ x + U0, exact for constant-rate rotatingMotion and
    linearMotion (omega x r for a drum) and second order otherwise.  The
    same screw places the wall at intermediate times of the step for
    callers that sub-cycle (findContacts with fraction < 1).

Usage
    In constant/wallProperties (see wallList):
    \verbatim
    drum
    {
        file        "drum.stl";     // constant/triSurface/drum.stl
        scale       0.001;          // optional, default 1
        material    steel;          // optional, default "wall"
        solidBodyMotionFunction rotatingMotion;     // optional
        origin      (0 0 0);
        axis        (0 0 1);
        omega       1.57;
        removeAt    0.5;            // optional: inactive from then on
    }
    \endverbatim

SourceFiles
    triSurfaceWall.C
    triSurfaceWallI.H

\*---------------------------------------------------------------------------*/

#ifndef triSurfaceWall_H
#define triSurfaceWall_H

#include "triSurface.H"
#include "septernion.H"
#include "solidBodyMotionFunction.H"
#include "boundBox.H"
#include "labelVector.H"
#include "indexedOctree.H"
#include "treeDataTriSurface.H"
#include "DynamicList.H"
#include "FixedList.H"
#include "foamVtkSeriesWriter.H"
#include "wallContact.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class Time;

/*---------------------------------------------------------------------------*\
                       Class triSurfaceWall Declaration
\*---------------------------------------------------------------------------*/

class triSurfaceWall
{
    // Private Data

        //- Wall name (the keyword in wallProperties)
        const word name_;

        //- Time (motion functions read its value)
        const Time& time_;

        //- Contact material of the wall
        word material_;

        //- The STL file read
        fileName file_;

        //- Surface in the body frame
        triSurface surf_;

        //- Optional motion
        autoPtr<solidBodyMotionFunction> motionPtr_;

        //- Time from which the wall is inactive (VGREAT: never)
        scalar removeAt_;

        //- Active (not yet removed)
        bool active_;

        //- Time index of the last move()
        label movedTimeIndex_;

        //- Body-to-world transformation at the current time
        septernion T_;

        //- Body-to-world transformation at the previous step
        septernion T0_;

        //- Screw of the last step: angle, unit axis
        scalar screwAngle_;
        vector screwAxis_;

        //- Screw of the last step: shift normal to and along the axis
        vector screwShift_;
        scalar screwAxial_;

        //- Wall velocity field U(x) = omega_ ^ x + U0_
        vector omega_;
        vector U0_;

        //- World bounding box at the current time
        boundBox bounds_;

        //- Body frames of the sub-steps k/nSub, k = 1 .. nSub - 1, of this
        //  step (prepareSubSteps): pb = A p + b, so that a query there
        //  needs no trigonometry.  A cache of the screw (cleared by move)
        mutable label nSubFrames_;
        mutable List<tensor> subFrameA_;
        mutable List<vector> subFrameB_;


        // Body-frame triangle data

            //- Global edge of each triangle edge (ab, bc, ca)
            List<FixedList<label, 3>> triEdges_;

            //- Unit face normals
            vectorField faceNormals_;


        // Body-frame search

            //- Octree of the triangles, built once in the body frame (the
            //  particles are mapped into it, so it is never rebuilt)
            autoPtr<indexedOctree<treeDataTriSurface>> tree_;

            //- Size of the surface (scales round-off tolerances)
            scalar length_;


        //- VTK file series
        vtk::seriesWriter series_;


    // Private Member Functions

        //- Read the surface, honouring 'file' and 'scale'
        void readSurface(const dictionary& dict);

        //- Edge addressing and normals
        void calcAddressing();

        //- Build the octree of the triangles
        void buildTree();

        //- Update active_ from removeAt_
        void updateActive();

        //- World bounding box from the current transformation
        void updateBounds();

        //- Screw and velocity field of the step T0_ -> T_
        void updateScrew(const scalar deltaT);

        //- Move a world point along the screw of the last step by the
        //  fraction mu of the step (mu may be negative)
        point screwMove(const point& x, const scalar mu) const;

        //- Rotate a world vector by the screw rotation, fraction mu
        vector screwRotate(const vector& v, const scalar mu) const;

        //- The sub-step frame of fraction (0, 1) if tabulated, else -1
        inline label subFrame(const scalar fraction) const;


public:

    // Constructors

        //- Construct from the wall's dictionary
        triSurfaceWall
        (
            const word& name,
            const dictionary& dict,
            const Time& runTime
        );

        //- No copy construct
        triSurfaceWall(const triSurfaceWall&) = delete;

        //- No copy assignment
        void operator=(const triSurfaceWall&) = delete;


    //- Destructor
    ~triSurfaceWall() = default;


    // Member Functions

        // Access

            //- Wall name
            inline const word& name() const;

            //- Contact material name
            inline const word& materialName() const;

            //- STL file name (full path)
            inline const fileName& file() const;

            //- Surface in the body frame
            inline const triSurface& surface() const;

            //- Is the wall still present
            inline bool active() const;

            //- Does the wall move
            inline bool moving() const;

            //- Body-to-world transformation at the current time
            inline const septernion& transformation() const;

            //- Angular velocity of the last step
            inline const vector& omega() const;

            //- Wall velocity at a world point
            inline vector velocity(const point& x) const;

            //- World bounding box at the current time
            inline const boundBox& bounds() const;


        // Evolution

            //- Update the transformation to the current time (once per
            //  time step; a second call in the same step does nothing)
            void move();

            //- Tabulate the body frames at the fractions k/nSub of this
            //  step (a sub-cycled step queries the wall at each): a query
            //  at one of them then maps points without trigonometry.
            //  Not thread-safe: call outside parallel regions
            void prepareSubSteps(const label nSub) const;


        // Query

            //- Append the contacts of the sphere (p, radius) with this
            //  wall to out, tagged with wallIndex.  fraction in (0, 1]
            //  places the wall at t - (1 - fraction)*deltaT (sub-cycles);
            //  1 is the current time.  Thread-safe.
            //  \return the number of contacts appended
            label findContacts
            (
                const point& p,
                const scalar radius,
                const label wallIndex,
                DynamicList<wallContact>& out,
                const scalar fraction = 1
            ) const;

            //- As above, testing only the given triangles: they must hold
            //  every triangle within the radius (candidateFaces() of a
            //  larger radius at a nearby body-frame point, Verlet-style)
            label findContacts
            (
                const point& p,
                const scalar radius,
                const label wallIndex,
                const labelUList& candidates,
                DynamicList<wallContact>& out,
                const scalar fraction = 1
            ) const;

            //- Distance from p to the nearest point of this wall at the
            //  current time if below radius, else radius (also when
            //  inactive).  Thread-safe.
            scalar nearestDistance(const point& p, const scalar radius) const;

            //- The first crossing of the segment start -> end (a drift)
            //  with this wall at the current time: hit gets the crossing
            //  point, the face normal turned towards start, the distance
            //  from start and the wall velocity there.  Thread-safe.
            //  \return whether the segment crosses the wall
            bool findCrossing
            (
                const point& start,
                const point& end,
                const label wallIndex,
                wallContact& hit
            ) const;

            //- The point p in the body frame (fraction as findContacts)
            point bodyPoint(const point& p, const scalar fraction = 1) const;

            //- Append the triangles within radius of the body-frame point
            //  pb (none if inactive)
            void candidateFaces
            (
                const point& pb,
                const scalar radius,
                DynamicList<label>& faces
            ) const;


        // Write

            //- Write VTK/<name>_<timeIndex>.vtp and VTK/<name>.vtp.series
            //  (an inactive wall writes an empty surface)
            void writeVTK();
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#include "triSurfaceWallI.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
