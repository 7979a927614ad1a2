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
    Foam::wallList

Description
    The STL walls of a case, read from constant/wallProperties (no file:
    no walls).  Shared by the fluid (SPH) and the grains (DEM).

Usage
    constant/wallProperties:
    \verbatim
    walls
    {
        box
        {
            file        "box.stl";      // constant/triSurface/box.stl
            material    steel;
        }
        drum
        {
            file        "drum.stl";
            scale       0.001;
            material    steel;
            solidBodyMotionFunction rotatingMotion;
            origin      (0 0 0);
            axis        (0 0 1);
            omega       1.57;
        }
        gate
        {
            file        "gate.stl";
            removeAt    0.5;
        }
    }
    \endverbatim

    In the solver, once per step after ++runTime:
    \verbatim
        walls.move();
        ...
        walls.findContacts(p, radius, contacts);   // const, thread-safe
        ...
        if (runTime.writeTime()) walls.writeVTK();
    \endverbatim

SourceFiles
    wallList.C

\*---------------------------------------------------------------------------*/

#ifndef wallList_H
#define wallList_H

#include "triSurfaceWall.H"
#include "PtrList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                          Class wallList Declaration
\*---------------------------------------------------------------------------*/

class wallList
:
    public PtrList<triSurfaceWall>
{
    // Private Data

        //- Bounding box of the active walls
        boundBox bounds_;


    // Private Member Functions

        //- Read the walls of a 'walls' sub-dictionary
        void read(const dictionary& wallsDict, const Time& runTime);

        //- Recompute bounds_
        void updateBounds();


public:

    // Static Data

        //- Name of the dictionary in constant/
        static const word dictName;


    // Constructors

        //- Read constant/wallProperties if present
        explicit wallList(const Time& runTime);

        //- Construct from a 'walls' dictionary (tests, utilities)
        wallList(const Time& runTime, const dictionary& wallsDict);

        //- No copy construct
        wallList(const wallList&) = delete;

        //- No copy assignment
        void operator=(const wallList&) = delete;


    // Member Functions

        //- Index of the wall of that name, -1 if none
        label findIndex(const word& name) const;

        //- Does any wall move
        bool moving() const;

        //- Move the walls to the current time (once per step)
        void move();

        //- Append every distinct contact of the sphere (p, radius) with
        //  the active walls.  fraction < 1 puts moving walls at
        //  t - (1 - fraction)*deltaT (sub-cycling).  Thread-safe.
        //  \return the number of contacts appended
        label findContacts
        (
            const point& p,
            const scalar radius,
            DynamicList<wallContact>& out,
            const scalar fraction = 1
        ) const;

        //- Distance from p to the nearest active wall if below radius,
        //  else radius.  Thread-safe.
        scalar nearestDistance(const point& p, const scalar radius) const;

        //- The nearest crossing of the segment start -> end with the
        //  active walls at the current time (see
        //  triSurfaceWall::findCrossing).  Thread-safe.
        //  \return whether any wall is crossed
        bool findCrossing
        (
            const point& start,
            const point& end,
            wallContact& hit
        ) const;

        //- Bounding box of the active walls at the current time
        inline const boundBox& bounds() const;

        //- Write each wall's VTK surface (call at write times)
        void writeVTK();
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

inline const Foam::boundBox& Foam::wallList::bounds() const
{
    return bounds_;
}

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
