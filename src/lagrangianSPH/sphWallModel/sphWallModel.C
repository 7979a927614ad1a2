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

#include "sphWallModel.H"
#include "threadBuffers.H"
#include "permuteList.H"
#include <algorithm>

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

constexpr Foam::label Foam::sphWallModel::cacheCapacity;


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::sphWallModel::findContacts
(
    const label i,
    const point& x,
    const scalar radius,
    DynamicList<wallContact>& contacts,
    label& nSearches
)
{
    const label nW = walls_.size();

    // Per-thread work space of the octree searches
    static thread_local DynamicList<label> faces;

    if (cacheState_.size())
    {
        label& state = cacheState_[i];
        label* end = cacheEnd_.begin() + i*nW;
        point* ref = cacheRef_.begin() + i*nW;
        label* cached = cacheFaces_.begin() + i*cacheCapacity;
        const scalar skinSqr = sqr(cacheSkin_);

        // Any triangle now within radius of the particle was within
        // radius + skin of where it was cached, relative to each wall
        bool valid = (state != 0);
        for (label k = 0; valid && k < nW; ++k)
        {
            valid = magSqr(walls_[k].bodyPoint(x) - ref[k]) <= skinSqr;
        }

        if (!valid)
        {
            ++nSearches;
            state = 1;
            label m = 0;
            for (label k = 0; k < nW; ++k)
            {
                ref[k] = walls_[k].bodyPoint(x);
                faces.clear();
                walls_[k].candidateFaces(ref[k], radius + cacheSkin_, faces);
                if (m + faces.size() > cacheCapacity)
                {
                    // Too many (a corner of fine triangles): search
                    // directly until the particle has moved on
                    state = 2;
                }
                else if (state == 1)
                {
                    std::sort(faces.begin(), faces.end());
                    std::copy(faces.begin(), faces.end(), cached + m);
                    m += faces.size();
                }
                end[k] = m;
            }
        }

        if (state == 1)
        {
            label b = 0;
            for (label k = 0; k < nW; ++k)
            {
                if (end[k] > b)
                {
                    walls_[k].findContacts
                    (
                        x, radius, k,
                        SubList<label>
                        (
                            cacheFaces_,
                            end[k] - b,
                            i*cacheCapacity + b
                        ),
                        contacts
                    );
                }
                b = end[k];
            }
            return;
        }
    }

    // Search the octrees; the same triangle order as from the cache
    ++nSearches;
    for (label k = 0; k < nW; ++k)
    {
        faces.clear();
        walls_[k].candidateFaces(walls_[k].bodyPoint(x), radius, faces);
        std::sort(faces.begin(), faces.end());
        walls_[k].findContacts(x, radius, k, faces, contacts);
    }
}


bool Foam::sphWallModel::keepOffWall
(
    const label i,
    const point& x0,
    UList<point>& x,
    UList<vector>& U
)
{
    wallContact c;
    if (!walls_.findCrossing(x0, x[i], c))
    {
        return false;
    }

    x[i] = x0;
    const scalar un = (U[i] - c.velocity) & c.normal;
    if (un < 0)
    {
        U[i] -= 2*un*c.normal;
    }
    // Query the walls at the next force evaluation
    clearance_[i] = 0;
    return true;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::sphWallModel::sphWallModel
(
    const dictionary& dict,
    const wallList& walls,
    const scalar dx,
    const scalar h,
    const scalar maxVelocitySqr
)
:
    walls_(walls),
    force_
    (
        sphWallForce::New
        (
            dict.subOrEmptyDict("wallForce"), dx, h, maxVelocitySqr
        )
    ),
    querySkin_(0),
    cacheSkin_(0),
    coeff_(0.5),
    stiffness_(0),
    nLimited_(0),
    nCrossings_(0)
{
    const dictionary nsDict(dict.subOrEmptyDict("neighbourSearch"));
    querySkin_ = h*nsDict.lookupOrDefault<scalar>("wallSkin", 2);
    cacheSkin_ = h*nsDict.lookupOrDefault<scalar>("wallCacheSkin", 0.5);
    if (!(querySkin_ >= 0) || !(cacheSkin_ >= 0))
    {
        FatalIOErrorInFunction(dict)
            << "entries 'neighbourSearch/wallSkin' and 'wallCacheSkin'"
            << " must be >= 0" << exit(FatalIOError);
    }

    const dictionary tsDict(dict.subOrEmptyDict("timeStep"));
    coeff_ = tsDict.lookupOrDefault<scalar>("wall", 0.5);
    if (!(coeff_ > 0))
    {
        FatalIOErrorInFunction(dict)
            << "entry 'timeStep/wall' must be > 0, got " << coeff_
            << exit(FatalIOError);
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::sphWallModel::resize(const label n)
{
    clearance_.setSize(n);
    clearance_ = 0;

    // No cached wall triangles (the cache is only ever a superset, so
    // dropping it changes nothing but the time)
    const label nW = walls_.size();
    cacheState_.setSize(cacheSkin_ > 0 ? n : 0);
    cacheState_ = 0;
    cacheEnd_.setSize(cacheState_.size()*nW);
    cacheFaces_.setSize(cacheState_.size()*cacheCapacity);
    cacheRef_.setSize(cacheState_.size()*nW);
}


void Foam::sphWallModel::permute
(
    const labelUList& order,
    const label n,
    const bool parallel
)
{
    permuteList(clearance_, order, n, 1, parallel);
    if (cacheState_.size())
    {
        const label nW = walls_.size();
        permuteList(cacheState_, order, n, 1, parallel);
        permuteList(cacheEnd_, order, n, nW, parallel);
        permuteList(cacheFaces_, order, n, cacheCapacity, parallel);
        permuteList(cacheRef_, order, n, nW, parallel);
    }
}


void Foam::sphWallModel::addForces
(
    const UList<point>& x,
    scalar* __restrict__ ax,
    scalar* __restrict__ ay,
    scalar* __restrict__ az,
    const bool parallel,
    scalar& nQueriesTotal,
    scalar& nSearchesTotal
)
{
    if (walls_.empty())
    {
        return;
    }

    const label n = x.size();
    const scalar r0 = force_->range();
    const scalar queryR = r0 + querySkin_;

    threadBuffers(contactBuffers_);

    // Largest contact stiffness (sum over a particle's contacts, as the
    // forces add): the time-step bound
    scalar kMax = 0;
    label nQueries = 0;
    label nSearches = 0;

    #pragma omp parallel if(parallel) \
        reduction(+:nQueries) reduction(+:nSearches)
    {
        label thread = 0;
        #ifdef _OPENMP
        thread = omp_get_thread_num();
        #endif
        DynamicList<wallContact>& contacts = contactBuffers_[thread];

        #pragma omp for schedule(dynamic, 512) reduction(max:kMax)
        for (label i = 0; i < n; ++i)
        {
            // Nothing within r0 can have come closer than the cleared
            // distance minus what both have moved since
            if (clearance_[i] > r0)
            {
                continue;
            }

            contacts.clear();
            ++nQueries;
            findContacts(i, x[i], queryR, contacts, nSearches);

            scalar dMin = queryR;
            for (const wallContact& c : contacts)
            {
                dMin = min(dMin, c.distance);
            }
            clearance_[i] = dMin;
            const vector f(force_->force(contacts));
            if (dMin < r0)
            {
                scalar k = 0;
                for (const wallContact& c : contacts)
                {
                    k += force_->stiffness(c.distance);
                }
                kMax = max(kMax, k);
            }
            ax[i] += f.x();
            ay[i] += f.y();
            az[i] += f.z();
        }
    }

    stiffness_ = kMax;
    nQueriesTotal += nQueries;
    nSearchesTotal += nSearches;
}


Foam::scalar Foam::sphWallModel::maxDeltaT() const
{
    return stiffness_ > 0 ? coeff_/std::sqrt(stiffness_) : GREAT;
}


void Foam::sphWallModel::countStep(const scalar dt)
{
    if (stiffness_ > 0 && dt >= (1 - 1e-9)*maxDeltaT())
    {
        ++nLimited_;
    }
}


Foam::scalar Foam::sphWallModel::displacement(const scalar dt) const
{
    // Rigid motion: |U(x)| = |omega ^ x + U0| is convex in x, so its
    // largest value over a wall is at a corner of the wall's box
    scalar umax = 0;
    for (const triSurfaceWall& w : walls_)
    {
        if (w.active() && w.moving())
        {
            const boundBox& bb = w.bounds();
            const pointField corners(bb.points());
            for (const point& corner : corners)
            {
                umax = max(umax, mag(w.velocity(corner)));
            }
        }
    }
    return 1.01*umax*dt;
}


// ************************************************************************* //
