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


\*---------------------------------------------------------------------------*/

#include "cylinderRegion.H"
#include "addToRunTimeSelectionTable.H"
#include "mathematicalConstants.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace particleRegions
{
    defineTypeNameAndDebug(cylinderRegion, 0);
    addToRunTimeSelectionTable(particleRegion, cylinderRegion, dictionary);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::particleRegions::cylinderRegion::cylinderRegion
(
    const dictionary& dict,
    const Time& runTime
)
:
    particleRegion(dict, runTime),
    point1_(dict.get<point>("point1")),
    point2_(dict.get<point>("point2")),
    radius_(dict.get<scalar>("radius")),
    axis_(point2_ - point1_),
    magSqrAxis_(magSqr(axis_))
{
    if (!(radius_ > 0))
    {
        FatalIOErrorInFunction(dict)
            << "entry 'radius' must be > 0, got " << radius_
            << exit(FatalIOError);
    }
    if (!(magSqrAxis_ > 0))
    {
        FatalIOErrorInFunction(dict)
            << "entries 'point1' and 'point2' must differ, both are "
            << point1_ << exit(FatalIOError);
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::particleRegions::cylinderRegion::inside(const point& p) const
{
    const vector d(p - point1_);
    const scalar t = (d & axis_)/magSqrAxis_;
    if (t < 0 || t > 1)
    {
        return false;
    }
    return magSqr(d - t*axis_) <= sqr(radius_);
}


Foam::boundBox Foam::particleRegions::cylinderRegion::bounds() const
{
    // The end discs reach r*sqrt(1 - a_d^2) along each axis d
    const vector a(axis_/std::sqrt(magSqrAxis_));
    vector ext;
    for (direction d = 0; d < 3; ++d)
    {
        ext[d] = radius_*std::sqrt(max(scalar(0), 1 - sqr(a[d])));
    }

    boundBox bb(min(point1_, point2_) - ext, max(point1_, point2_) + ext);
    return bb;
}


Foam::scalar Foam::particleRegions::cylinderRegion::volume() const
{
    return
        constant::mathematical::pi*sqr(radius_)*std::sqrt(magSqrAxis_);
}


// ************************************************************************* //
