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

InNamespace
    Foam

Description
    writeLastGoodState(runTime): writes every object registered on
    runTime (the clouds, their books, uniform/time) at the start of the
    current step, t - deltaT, and sets the time back to t.  A solver calls
    it when a cloud stops the run on a non-physical state after restoring
    the state at the start of the step, so that a restart from latestTime
    continues from a complete state.  With a writeMarker the folder is
    marked complete, as the solver marks its write times.

SourceFiles
    writeLastGoodState.C

\*---------------------------------------------------------------------------*/

#ifndef writeLastGoodState_H
#define writeLastGoodState_H

#include "Time.H"
#include "writeMarker.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

//- Write the case at t - deltaT, the start of the current step, and then
//  the marker that the folder is complete (if given)
void writeLastGoodState(Time& runTime, const writeMarker* marker = nullptr);

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
