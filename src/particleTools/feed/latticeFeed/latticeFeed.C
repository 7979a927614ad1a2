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

#include "latticeFeed.H"
#include "ListOps.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::latticeFeed::latticeFeed
(
    const dictionary& dict,
    const Time& runTime,
    const scalar dx,
    const vector& g
)
:
    name_(dict.dictName()),
    dx_(dx),
    volumeFlowRate_(dict.get<scalar>("volumeFlowRate")),
    start_(dict.get<scalar>("start")),
    interval_(dict.get<scalar>("interval")),
    end_(dict.lookupOrDefault<scalar>("end", GREAT)),
    U_(dict.lookupOrDefault<vector>("U", Zero)),
    lattice_()
{
    if (!(dx_ > 0))
    {
        FatalErrorInFunction
            << "feed " << name_ << ": lattice spacing must be > 0, got "
            << dx_ << exit(FatalError);
    }
    if (volumeFlowRate_ < 0)
    {
        FatalIOErrorInFunction(dict)
            << "entry 'volumeFlowRate' must be >= 0, got "
            << volumeFlowRate_ << exit(FatalIOError);
    }
    if (!(interval_ > 0))
    {
        FatalIOErrorInFunction(dict)
            << "entry 'interval' must be > 0, got " << interval_
            << exit(FatalIOError);
    }

    const autoPtr<particleRegion> region
    (
        particleRegion::New(dict.subDict("region"), runTime)
    );
    const pointField pts(region->lattice(dx_));

    // Highest first: chunks fill the region from the top, as far from the
    // free surface below as the region allows; the sort is stable, so
    // each layer keeps the lattice order
    const vector up(mag(g) > VSMALL ? -g/mag(g) : vector(0, 1, 0));
    scalarList depth(pts.size());
    forAll(pts, i)
    {
        depth[i] = -(pts[i] & up);
    }
    const labelList order(sortedOrder(depth));
    lattice_ = pointField(pts, order);

    // The largest chunk (a chunk may exceed the mean by one particle)
    const label nMax =
        label(std::ceil(volumeFlowRate_*interval_/pow3(dx_))) + 1;
    if (nMax > lattice_.size())
    {
        FatalIOErrorInFunction(dict)
            << "feed " << name_ << ": a chunk of "
            << volumeFlowRate_*interval_ << " m3 needs up to " << nMax
            << " particles at spacing " << dx_ << " but the region holds "
            << lattice_.size() << ": enlarge the region or shorten"
            << " 'interval'" << exit(FatalIOError);
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::label Foam::latticeFeed::nChunks(const scalar t) const
{
    // Tolerance: a restart time read back from its folder, or a time
    // accumulated step by step, may miss t_k by round-off
    const scalar tol = 1e-9*interval_;
    const scalar tEnd = min(t, end_);
    if (tEnd < start_ - tol)
    {
        return 0;
    }
    return label(std::floor((tEnd - start_ + tol)/interval_)) + 1;
}


Foam::label Foam::latticeFeed::nParticles(const label k) const
{
    return label(std::floor(volumeFlowRate_*k*interval_/pow3(dx_) + 0.5));
}


Foam::label Foam::latticeFeed::inject
(
    const scalar t0,
    const scalar t1,
    DynamicList<point>& positions
) const
{
    const label k0 = nChunks(t0);
    const label k1 = nChunks(t1);

    label n = 0;
    for (label k = k0; k < k1; ++k)
    {
        const label nk = chunkSize(k);
        for (label i = 0; i < nk; ++i)
        {
            positions.append(lattice_[i]);
        }
        n += nk;
    }
    return n;
}


// ************************************************************************* //
