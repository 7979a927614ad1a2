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

inline const Foam::word& Foam::triSurfaceWall::name() const
{
    return name_;
}


inline const Foam::word& Foam::triSurfaceWall::materialName() const
{
    return material_;
}


inline const Foam::fileName& Foam::triSurfaceWall::file() const
{
    return file_;
}


inline const Foam::triSurface& Foam::triSurfaceWall::surface() const
{
    return surf_;
}


inline bool Foam::triSurfaceWall::active() const
{
    return active_;
}


inline bool Foam::triSurfaceWall::moving() const
{
    return motionPtr_.valid();
}


inline const Foam::septernion& Foam::triSurfaceWall::transformation() const
{
    return T_;
}


inline const Foam::vector& Foam::triSurfaceWall::omega() const
{
    return omega_;
}


inline Foam::vector Foam::triSurfaceWall::velocity(const point& x) const
{
    return (omega_ ^ x) + U0_;
}


inline Foam::label Foam::triSurfaceWall::subFrame
(
    const scalar fraction
) const
{
    if (nSubFrames_ > 1)
    {
        const label k = label(fraction*nSubFrames_ + 0.5);
        if
        (
            k > 0 && k < nSubFrames_
         && mag(fraction*nSubFrames_ - k) < 1e-9
        )
        {
            return k;
        }
    }
    return -1;
}


inline const Foam::boundBox& Foam::triSurfaceWall::bounds() const
{
    return bounds_;
}


// ************************************************************************* //
