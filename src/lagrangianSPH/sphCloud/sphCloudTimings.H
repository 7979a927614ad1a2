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

Class
    Foam::sphCloudTimings

Description
    The wall-clock and CPU time split of sphCloud::evolve() and its
    counters, reported at write times with 'profiling true' and read by
    the benchmarks.

\*---------------------------------------------------------------------------*/

#ifndef sphCloudTimings_H
#define sphCloudTimings_H

#include "scalar.H"
#include "label.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

//- Wall-clock time split of evolve(), seconds
struct sphCloudTimings
{
    scalar search = 0;          //- binning, reordering, packing
    scalar forces = 0;          //- pair loops
    scalar walls = 0;           //- wall forces
    scalar integration = 0;     //- kicks, drift, checks
    scalar output = 0;          //- restart fields and VTK
    label nSteps = 0;           //- steps advanced
    scalar particleSteps = 0;   //- sum over steps of the particle count
    label nRebuilds = 0;        //- neighbour-search rebuilds
    label nRegrids = 0;         //- of which binned twice (removals)
    scalar cpu = 0;             //- process CPU seconds of evolve()
    scalar cpuForces = 0;       //- process CPU seconds of pair loops
    scalar wallQueries = 0;     //- particles' wall-contact queries
    scalar wallSearches = 0;    //- of which searched the octrees

    scalar total() const
    {
        return search + forces + walls + integration + output;
    }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
