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

Function
    Foam::triangleClosestPoint

Description
    Closest point of a triangle (a, b, c) to a point p, with the feature
    of the triangle it lies on: the face interior, one of the edges
    ab (0), bc (1), ca (2), or one of the vertices a (0), b (1), c (2).

    Voronoi-region classification after Ericson, Real-Time Collision
    Detection (2005), section 5.1.5.  Points on the boundary of a region
    are classified as the lower-dimensional feature (edge or vertex), so
    that neighbouring triangles agree on shared features.

SourceFiles
    triangleClosestPoint.H

\*---------------------------------------------------------------------------*/

#ifndef triangleClosestPoint_H
#define triangleClosestPoint_H

#include "point.H"
#include "label.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

//- Result of triangleClosestPoint
struct triangleHit
{
    //- Closest point
    point position;

    //- 0 face, 1 edge, 2 vertex (as wallContact::featureType)
    label feature;

    //- Local edge (0 ab, 1 bc, 2 ca) or vertex (0 a, 1 b, 2 c); -1 face
    label index;
};


//- Closest point of triangle (a, b, c) to p
inline triangleHit triangleClosestPoint
(
    const point& p,
    const point& a,
    const point& b,
    const point& c
)
{
    const vector ab(b - a);
    const vector ac(c - a);

    const vector ap(p - a);
    const scalar d1 = (ab & ap);
    const scalar d2 = (ac & ap);
    if (d1 <= 0 && d2 <= 0)
    {
        return triangleHit{a, 2, 0};
    }

    const vector bp(p - b);
    const scalar d3 = (ab & bp);
    const scalar d4 = (ac & bp);
    if (d3 >= 0 && d4 <= d3)
    {
        return triangleHit{b, 2, 1};
    }

    const scalar vc = d1*d4 - d3*d2;
    if (vc <= 0 && d1 >= 0 && d3 <= 0)
    {
        const scalar v = d1/(d1 - d3);
        return triangleHit{a + v*ab, 1, 0};
    }

    const vector cp(p - c);
    const scalar d5 = (ab & cp);
    const scalar d6 = (ac & cp);
    if (d6 >= 0 && d5 <= d6)
    {
        return triangleHit{c, 2, 2};
    }

    const scalar vb = d5*d2 - d1*d6;
    if (vb <= 0 && d2 >= 0 && d6 <= 0)
    {
        const scalar w = d2/(d2 - d6);
        return triangleHit{a + w*ac, 1, 2};
    }

    const scalar va = d3*d6 - d5*d4;
    if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0)
    {
        const scalar w = (d4 - d3)/((d4 - d3) + (d5 - d6));
        return triangleHit{b + w*(c - b), 1, 1};
    }

    const scalar denom = 1/(va + vb + vc);
    return triangleHit{a + (vb*denom)*ab + (vc*denom)*ac, 0, -1};
}


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
