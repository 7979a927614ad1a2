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

#include "triSurfaceRegion.H"
#include "addToRunTimeSelectionTable.H"
#include "surfaceChecks.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace particleRegions
{
    defineTypeNameAndDebug(triSurfaceRegion, 0);
    addToRunTimeSelectionTable(particleRegion, triSurfaceRegion, dictionary);
}
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::fileName Foam::particleRegions::triSurfaceRegion::surfaceFile
(
    const dictionary& dict,
    const Time& runTime
)
{
    fileName file(dict.get<fileName>("file"));
    file.expand();
    if (!file.isAbsolute())
    {
        file = runTime.path()/runTime.constant()/"triSurface"/file;
    }
    if (!isFile(file))
    {
        FatalIOErrorInFunction(dict)
            << "entry 'file': surface file " << file << " not found"
            << exit(FatalIOError);
    }
    return file;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::particleRegions::triSurfaceRegion::triSurfaceRegion
(
    const dictionary& dict,
    const Time& runTime
)
:
    particleRegion(dict, runTime),
    file_(surfaceFile(dict, runTime)),
    surf_(file_, dict.lookupOrDefault<scalar>("scale", 1)),
    search_(surf_)
{
    if (surf_.empty())
    {
        FatalIOErrorInFunction(dict)
            << "region '" << name_ << "': surface file " << file_
            << " (keyword 'file') has no triangles" << exit(FatalIOError);
    }

    // calcInside is meaningless for an open surface or one with facets
    // without a normal: every edge of a closed one is shared by exactly
    // two triangles
    const string what("region '" + name_ + "'");
    surfaceChecks::checkFacets(surf_, file_, dict, what);
    surfaceChecks::checkClosed(surf_, file_, dict, what);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::particleRegions::triSurfaceRegion::inside(const point& p) const
{
    return search_.calcInside(pointField(1, p))[0];
}


Foam::boolList Foam::particleRegions::triSurfaceRegion::inside
(
    const pointField& points
) const
{
    return search_.calcInside(points);
}


Foam::boundBox Foam::particleRegions::triSurfaceRegion::bounds() const
{
    return boundBox(surf_.localPoints());
}


Foam::scalar Foam::particleRegions::triSurfaceRegion::volume() const
{
    const pointField& pts = surf_.points();
    scalar v6 = 0;
    for (const labelledTri& f : surf_)
    {
        v6 += pts[f[0]] & (pts[f[1]] ^ pts[f[2]]);
    }
    return mag(v6)/6;
}


// ************************************************************************* //
