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

#include "demNeighbourLists.H"
#include <algorithm>

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::demNeighbourLists::buildWallCandidates
(
    const UList<point>& x,
    const UList<scalar>& d,
    const scalar fraction
)
{
    const label n = x.size();
    const scalar s = skin();
    const label nMoving = movingWalls_.size();

    wallCandStart_.setSize(n + 1);
    wallCandWall_.clear();
    wallCandFace_.clear();
    xBody0_.setSize(n*nMoving);

    DynamicList<label> faces;
    for (label i = 0; i < n; ++i)
    {
        wallCandStart_[i] = wallCandFace_.size();
        label k = 0;
        forAll(walls_, walli)
        {
            const triSurfaceWall& w = walls_[walli];
            const point pb(w.bodyPoint(x[i], fraction));
            if (w.moving())
            {
                xBody0_[i*nMoving + k++] = pb;
            }
            faces.clear();
            w.candidateFaces(pb, 0.5*d[i] + s, faces);

            // Triangle order: contacts are then found in the same order
            // whatever the superset (exact restarts)
            std::sort(faces.begin(), faces.end());
            for (const label f : faces)
            {
                wallCandWall_.append(walli);
                wallCandFace_.append(f);
            }
        }
    }
    wallCandStart_[n] = wallCandFace_.size();
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::demNeighbourLists::demNeighbourLists
(
    const dictionary& dict,
    const wallList& walls
)
:
    walls_(walls),
    skinFactor_(dict.lookupOrDefault<scalar>("neighbourSkin", 0.25)),
    cutoff_(1),
    nBuilds_(0),
    cll_(1),
    nl_(),
    start_(),
    nbr_(),
    x0_(),
    wallCandStart_(),
    wallCandWall_(),
    wallCandFace_(),
    xBody0_(),
    movingWalls_()
{
    if (!(skinFactor_ > 0))
    {
        FatalIOErrorInFunction(dict)
            << "entry 'neighbourSkin' must be > 0, got " << skinFactor_ << nl
            << exit(FatalIOError);
    }

    DynamicList<label> moving;
    forAll(walls_, walli)
    {
        if (walls_[walli].moving())
        {
            moving.append(walli);
        }
    }
    movingWalls_.transfer(moving);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::demNeighbourLists::setCutoff(const UList<scalar>& d)
{
    // Search radius: largest diameter plus the skin
    scalar dMax = 0;
    for (const scalar di : d)
    {
        dMax = max(dMax, di);
    }
    if (dMax <= 0)
    {
        dMax = 1;
    }
    cutoff_ = (1 + skinFactor_)*dMax;

    cll_.setCellSize(cutoff_);
}


const Foam::labelList& Foam::demNeighbourLists::cellOrder
(
    const UList<point>& x
)
{
    cll_.build(x);
    return cll_.sortedIndices();
}


void Foam::demNeighbourLists::build
(
    const UList<point>& x,
    const UList<scalar>& d,
    const labelUList& ids,
    const scalar fraction,
    const bool parallel
)
{
    const label n = x.size();
    ++nBuilds_;

    cll_.build(x);
    nl_.build(cll_, x, n, cutoff_);

    start_ = nl_.start();
    nbr_ = nl_.neighbours();

    // Sum order of the contacts: by partner id
    #pragma omp parallel for schedule(static) if(parallel)
    for (label i = 0; i < n; ++i)
    {
        std::sort
        (
            nbr_.begin() + start_[i],
            nbr_.begin() + start_[i + 1],
            [&](const label p, const label q) { return ids[p] < ids[q]; }
        );
    }

    buildWallCandidates(x, d, fraction);

    x0_ = x;
}


// ************************************************************************* //
