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
    Foam::runProgress

Description
    Progress report of a long run, the way users of OpenFOAM solvers
    expect it: simulated time, time step, particles per cloud, wall time
    and an estimate of the wall time left to endTime, from the rate of
    the run since it (re)started.  Between the full reports of the write
    times, a one-line report every progressInterval seconds of wall time,
    so that a long run is never silent for long.

Usage
    In system/controlDict:
    \verbatim
    progressInterval    20;     // optional: wall seconds between the
                                // one-line reports (0: none)
    \endverbatim

SourceFiles
    runProgress.C

\*---------------------------------------------------------------------------*/

#ifndef runProgress_H
#define runProgress_H

#include "Time.H"
#include "clockTime.H"
#include "DynamicList.H"
#include "Tuple2.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                         Class runProgress Declaration
\*---------------------------------------------------------------------------*/

class runProgress
{
    // Private Data

        //- Time
        const Time& time_;

        //- Simulated time at (re)start
        const scalar startTime_;

        //- Wall clock since (re)start
        clockTime clock_;

        //- Steps since (re)start
        label nSteps_;

        //- Wall seconds between the one-line reports (0: none)
        scalar interval_;

        //- Wall clock of the last report
        mutable scalar lastReport_;


public:

    // Constructors

        //- Construct from Time, at the start of the loop
        explicit runProgress(const Time& runTime);


    // Member Functions

        //- Count one time step
        void step()
        {
            ++nSteps_;
        }

        //- Is a one-line report due (progressInterval since the last)?
        bool due() const;

        //- Wall seconds since (re)start
        scalar elapsed() const;

        //- Estimated wall seconds left to endTime
        scalar remaining() const;

        //- Print one progress block, counts as (cloud name, particles);
        //  brief: one line
        void report
        (
            Ostream& os,
            const UList<Tuple2<word, label>>& counts,
            const bool brief = false
        ) const;

        //- Format seconds as h:mm:ss
        static string hms(const scalar seconds);
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
