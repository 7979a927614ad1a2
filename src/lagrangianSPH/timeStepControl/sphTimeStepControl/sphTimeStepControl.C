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

#include "sphTimeStepControl.H"
#include "checkKeywords.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::sphTimeStepControl::sphTimeStepControl(const dictionary& dict)
:
    cfl_(0.2),
    viscous_(0.125),
    force_(0.25)
{
    const dictionary tsDict(dict.subOrEmptyDict("timeStep"));
    checkKeywords
    (
        tsDict, "timeStep", wordList({"CFL", "viscous", "force", "wall"})
    );
    cfl_ = tsDict.lookupOrDefault<scalar>("CFL", 0.2);
    viscous_ = tsDict.lookupOrDefault<scalar>("viscous", 0.125);
    force_ = tsDict.lookupOrDefault<scalar>("force", 0.25);
    if (!(cfl_ > 0) || !(viscous_ > 0) || !(force_ > 0))
    {
        FatalIOErrorInFunction(dict)
            << "entries 'timeStep/CFL', 'viscous' and 'force' must be > 0,"
            << " got " << cfl_ << ", " << viscous_ << ", " << force_
            << exit(FatalIOError);
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::sphTimeStepControl::maxDeltaT
(
    const scalar h,
    const scalar c,
    const scalar nu,
    const scalar u2Max,
    const scalar a2Max,
    const scalar wallDeltaT
) const
{
    scalar dt = cfl_*h/(c + std::sqrt(u2Max));
    if (a2Max > 0)
    {
        dt = min(dt, force_*std::sqrt(h/std::sqrt(a2Max)));
    }
    if (nu > 0)
    {
        dt = min(dt, viscous_*h*h/nu);
    }
    return min(dt, wallDeltaT);
}


// ************************************************************************* //
