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
    Foam::sphWallModel

Description
    The fluid's walls: the repulsive force of the STL walls on the fluid
    particles (a run-time selectable sphWallForce: Monaghan 1994, or
    Monaghan & Kajtar 2009), the time-step bound of the stiffest contact,
    and the undoing of a drift that crossed a wall.

    Force: f_a = sum_w f(d_aw) n_aw over the wall triangles within the
    force's range r0 of particle a (sphWallForce).  Its time-step bound:
    a repulsive force changes over r/(p1 + 1), not over h, so
    \verbatim
        dt <= wall/sqrt(max_a sum_w -df/dr(d_aw))      (omega dt <= wall)
    \endverbatim
    over the particles nearer a wall than r0; leapfrog hands energy to a
    particle that meets an oscillation with omega dt > 1.

    Drift through a wall: a particle that drifts further than r0 in one
    step (only a non-physically fast one) can pass a wall, where the force
    pushes it on outwards; such a drift is undone and the particle's
    velocity relative to the wall reflected (elastic, like the force).

    Costs: a lower bound of each particle's distance to the walls
    (clearance) spares most particles the query; the wall triangles within
    the query radius plus cacheSkin are cached per particle (a superset,
    so the contacts are exactly those of a search) while it has moved less
    than cacheSkin relative to every wall.

Usage
    In constant/sphProperties:
    \verbatim
    wallForce       { type monaghan; D 19.6; r0 0.01; } // sphWallForce
    timeStep        { wall 0.5; }   // omega dt bound of the contacts
    neighbourSearch
    {
        wallSkin        2;          // extra range of the queries, in h
        wallCacheSkin   0.5;        // cache's movement allowance, in h
                                    // (0: no cache)
    }
    \endverbatim

SourceFiles
    sphWallModel.C
    sphWallModelI.H

\*---------------------------------------------------------------------------*/

#ifndef sphWallModel_H
#define sphWallModel_H

#include "wallList.H"
#include "sphWallForce.H"
#include "pointField.H"
#include "vectorField.H"
#include "scalarField.H"
#include "labelList.H"
#include "DynamicList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                        Class sphWallModel Declaration
\*---------------------------------------------------------------------------*/

class sphWallModel
{
public:

    //- Wall triangles cached per particle
    static constexpr label cacheCapacity = 32;


private:

    // Private Data

        //- The walls
        const wallList& walls_;

        //- The repulsive force
        autoPtr<sphWallForce> force_;

        //- Extra range of the wall queries
        scalar querySkin_;

        //- Body-frame movement allowed to a particle since its wall
        //  triangles were cached (0: no cache)
        scalar cacheSkin_;

        //- omega dt bound of the wall contacts
        scalar coeff_;

        //- Largest contact stiffness -df/dr of the last evaluation (1/s^2)
        scalar stiffness_;

        //- Steps whose time step the wall bound set
        label nLimited_;

        //- Drifts through a wall undone
        label nCrossings_;

        //- Lower bound of each particle's distance to the nearest wall
        scalarField clearance_;

        //- Per particle: cacheCapacity triangle slots, wall by wall in
        //  ascending order (cacheFaces_), the end of each wall's run
        //  (cacheEnd_, nWalls a particle), the body-frame point of each
        //  wall when they were found (cacheRef_) and the state
        //  (cacheState_: 0 none, 1 cached, 2 too many triangles: searched
        //  directly until it has moved)
        labelList cacheState_;
        labelList cacheEnd_;
        labelList cacheFaces_;
        List<point> cacheRef_;

        //- Per-thread contact buffers
        List<DynamicList<wallContact>> contactBuffers_;


    // Private Member Functions

        //- Append the contacts of particle i at x within radius, wall by
        //  wall and triangle by triangle in ascending order, from its
        //  cache or the walls' octrees; counts the searches
        void findContacts
        (
            const label i,
            const point& x,
            const scalar radius,
            DynamicList<wallContact>& contacts,
            label& nSearches
        );

        //- Put particle i back at x0 if its drift to x[i] crossed a wall,
        //  reflecting its velocity relative to the wall
        bool keepOffWall
        (
            const label i,
            const point& x0,
            UList<point>& x,
            UList<vector>& U
        );


public:

    // Constructors

        //- Construct from constant/sphProperties for a lattice spacing dx,
        //  smoothing length h and the square of the largest velocity
        sphWallModel
        (
            const dictionary& dict,
            const wallList& walls,
            const scalar dx,
            const scalar h,
            const scalar maxVelocitySqr
        );

        //- No copy construct
        sphWallModel(const sphWallModel&) = delete;

        //- No copy assignment
        void operator=(const sphWallModel&) = delete;


    // Member Functions

        // Access

            //- The walls
            const wallList& walls() const
            {
                return walls_;
            }

            //- The repulsive force
            const sphWallForce& force() const
            {
                return *force_;
            }

            //- Steps whose time step the wall bound set
            label nLimited() const
            {
                return nLimited_;
            }

            //- Drifts through a wall undone so far
            label nCrossings() const
            {
                return nCrossings_;
            }


        // Particles

            //- Size the per-particle data to n particles; new ones have
            //  no clearance and no cached triangles
            void resize(const label n);

            //- Follow a sortedCellList rebuild (order[0..n))
            void permute(const labelUList& order, const label n, bool par);

            //- Particle i drifted by dist from x0 to x[i]: lower its
            //  clearance and undo the drift if it crossed a wall.
            //  Thread-safe per particle.  \return whether it was undone
            inline bool drifted
            (
                const label i,
                const scalar dist,
                const point& x0,
                UList<point>& x,
                UList<vector>& U
            );

            //- Count n drifts undone (after a parallel loop)
            void countCrossings(const label n)
            {
                nCrossings_ += n;
            }


        // Evaluation

            //- Add the wall forces at x to the accelerations (ax, ay, az);
            //  counts the queries and the octree searches
            void addForces
            (
                const UList<point>& x,
                scalar* __restrict__ ax,
                scalar* __restrict__ ay,
                scalar* __restrict__ az,
                const bool parallel,
                scalar& nQueries,
                scalar& nSearches
            );

            //- Time-step bound of the stiffest contact, GREAT without one
            scalar maxDeltaT() const;

            //- Count the step of size dt if the wall bound set it
            void countStep(const scalar dt);

            //- Bound on the displacement of the moving walls in a step dt
            scalar displacement(const scalar dt) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#include "sphWallModelI.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
