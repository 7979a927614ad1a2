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

#include "taitEquationOfState.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::taitEquationOfState::taitEquationOfState(const dictionary& dict)
:
    rho0_(dict.get<scalar>("rho0")),
    gamma_(dict.lookupOrDefault<scalar>("gamma", 1)),
    c_(0),
    maxVelocity_(0),
    B_(0)
{
    if (!(rho0_ > 0))
    {
        FatalIOErrorInFunction(dict)
            << "entry 'rho0' must be > 0, got " << rho0_
            << exit(FatalIOError);
    }
    if (!(gamma_ >= 1))
    {
        FatalIOErrorInFunction(dict)
            << "entry 'gamma' must be >= 1, got " << gamma_
            << exit(FatalIOError);
    }

    if (dict.found("c"))
    {
        c_ = dict.get<scalar>("c");
        maxVelocity_ = dict.lookupOrDefault<scalar>("maxVelocity", c_/10);
    }
    else if (dict.found("maxVelocity"))
    {
        // The paper's rule: density varies by about 1 % at Mach 0.1
        maxVelocity_ = dict.get<scalar>("maxVelocity");
        c_ = 10*maxVelocity_;
    }
    else
    {
        FatalIOErrorInFunction(dict)
            << "give the speed of sound, entry 'c', or the largest expected"
            << " velocity, entry 'maxVelocity' (then c = 10 maxVelocity)"
            << exit(FatalIOError);
    }

    if (!(c_ > 0) || !(maxVelocity_ > 0))
    {
        FatalIOErrorInFunction(dict)
            << "entries 'c' and 'maxVelocity' must be > 0, got c = " << c_
            << ", maxVelocity = " << maxVelocity_
            << exit(FatalIOError);
    }

    B_ = rho0_*c_*c_/gamma_;
}


// ************************************************************************* //
