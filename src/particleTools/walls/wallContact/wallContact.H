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
    Foam::wallContact

Description
    One contact of a sphere with a wall: the closest point on the wall, the
    unit normal from the wall towards the sphere centre, the distance from
    the centre to that point and the wall velocity there.

    feature says which part of the triangle the closest point lies on:
    0 the face interior, 1 an edge, 2 a vertex (see triSurfaceWall).

SourceFiles
    wallContact.H

\*---------------------------------------------------------------------------*/

#ifndef wallContact_H
#define wallContact_H

#include "point.H"
#include "label.H"
#include "scalar.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                         Struct wallContact Declaration
\*---------------------------------------------------------------------------*/

struct wallContact
{
    //- Kind of closest feature
    enum featureType : label
    {
        FACE = 0,
        EDGE = 1,
        VERTEX = 2
    };

    //- Index of the wall in its wallList
    label wall;

    //- Triangle of the wall (body-frame surface index)
    label face;

    //- Closest point on the wall (world frame)
    point position;

    //- Unit normal from the wall towards the sphere centre
    vector normal;

    //- Distance from the sphere centre to position
    scalar distance;

    //- Wall velocity at position
    vector velocity;

    //- 0 face, 1 edge, 2 vertex
    label feature;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
