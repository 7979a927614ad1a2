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

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

inline Foam::scalar Foam::demNeighbourLists::skin() const
{
    return skinFactor_*(cutoff_/(1 + skinFactor_));
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

inline bool Foam::demNeighbourLists::valid(const label n) const
{
    return
    (
        x0_.size() == n
     && start_.size() == n + 1
     && wallCandStart_.size() == n + 1
    );
}


inline bool Foam::demNeighbourLists::movedTooFar
(
    const label i,
    const point& x,
    const scalar fraction
) const
{
    const scalar limitSqr = sqr(0.5*skin());
    if (magSqr(x - x0_[i]) > limitSqr)
    {
        return true;
    }

    const label nMoving = movingWalls_.size();
    for (label k = 0; k < nMoving; ++k)
    {
        const point pb(walls_[movingWalls_[k]].bodyPoint(x, fraction));
        if (magSqr(pb - xBody0_[i*nMoving + k]) > limitSqr)
        {
            return true;
        }
    }
    return false;
}


inline const Foam::labelList& Foam::demNeighbourLists::start() const
{
    return start_;
}


inline const Foam::labelList& Foam::demNeighbourLists::neighbours() const
{
    return nbr_;
}


inline const Foam::labelList&
Foam::demNeighbourLists::wallCandidateStart() const
{
    return wallCandStart_;
}


inline const Foam::labelUList&
Foam::demNeighbourLists::wallCandidateWall() const
{
    return wallCandWall_;
}


inline const Foam::labelUList&
Foam::demNeighbourLists::wallCandidateFace() const
{
    return wallCandFace_;
}


inline Foam::label Foam::demNeighbourLists::nBuilds() const
{
    return nBuilds_;
}


// ************************************************************************* //
