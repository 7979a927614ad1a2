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

// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

inline Foam::vectorField& Foam::contactHistory::pairXi()
{
    return pairXi_;
}


inline Foam::label Foam::contactHistory::matchWall
(
    const label i,
    const label wall,
    const vector& n,
    const wallFlags& used
) const
{
    const label base = i*nWallSlots;
    label best = -1;
    scalar bestDot = 0.5;
    for (label s = 0; s < nWallSlots; ++s)
    {
        if (!used[s] && wallSlotWall_[base + s] == wall)
        {
            const scalar dot = (n & wallSlotNormal_[base + s]);
            if (dot > bestDot)
            {
                bestDot = dot;
                best = s;
            }
        }
    }
    return best;
}


inline const Foam::vector& Foam::contactHistory::wallXi
(
    const label i,
    const label s
) const
{
    return wallSlotXi_[i*nWallSlots + s];
}


inline void Foam::contactHistory::setWall
(
    const label i,
    const wallLabels& wall,
    const wallVectors& normal,
    const wallVectors& xi
)
{
    const label base = i*nWallSlots;
    for (label s = 0; s < nWallSlots; ++s)
    {
        wallSlotWall_[base + s] = wall[s];
        wallSlotNormal_[base + s] = normal[s];
        wallSlotXi_[base + s] = xi[s];
    }
}


// ************************************************************************* //
