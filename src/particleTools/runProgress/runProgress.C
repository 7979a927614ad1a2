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

#include "runProgress.H"
#include <cstdio>

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::runProgress::runProgress(const Time& runTime)
:
    time_(runTime),
    startTime_(runTime.value()),
    clock_(),
    nSteps_(0),
    interval_
    (
        runTime.controlDict().lookupOrDefault<scalar>("progressInterval", 20)
    ),
    lastReport_(0)
{
    if (!(interval_ >= 0))
    {
        FatalIOErrorInFunction(runTime.controlDict())
            << "entry 'progressInterval' must be >= 0 (wall seconds between"
            << " the one-line progress reports, 0: none), got " << interval_
            << exit(FatalIOError);
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::runProgress::elapsed() const
{
    return clock_.elapsedTime();
}


bool Foam::runProgress::due() const
{
    return interval_ > 0 && elapsed() - lastReport_ >= interval_;
}


Foam::scalar Foam::runProgress::remaining() const
{
    const scalar done = time_.value() - startTime_;
    const scalar left = time_.endTime().value() - time_.value();
    if (done <= 0)
    {
        return 0;
    }
    return max(left, scalar(0))*elapsed()/done;
}


Foam::string Foam::runProgress::hms(const scalar seconds)
{
    const long s = long(seconds + 0.5);
    char buf[64];
    std::snprintf
    (
        buf, sizeof(buf), "%ld:%02ld:%02ld", s/3600, (s/60) % 60, s % 60
    );
    return string(buf);
}


void Foam::runProgress::report
(
    Ostream& os,
    const UList<Tuple2<word, label>>& counts,
    const bool brief
) const
{
    lastReport_ = elapsed();

    if (brief)
    {
        os  << "Progress: Time = " << time_.timeName()
            << "  deltaT = " << time_.deltaTValue()
            << "  steps = " << nSteps_;
        for (const Tuple2<word, label>& c : counts)
        {
            os  << "  " << c.first() << " = " << c.second();
        }
        os  << "  wall = " << hms(lastReport_).c_str()
            << "  left = " << hms(remaining()).c_str() << endl;
        return;
    }

    os  << "Time = " << time_.timeName()
        << "  deltaT = " << time_.deltaTValue()
        << "  steps = " << nSteps_;
    for (const Tuple2<word, label>& c : counts)
    {
        os  << "  " << c.first() << " = " << c.second();
    }
    os  << nl
        << "    wall time = " << hms(elapsed()).c_str()
        << "  estimated time left = " << hms(remaining()).c_str()
        << "  (" << 100*(time_.value() - time_.startTime().value())
                    /max(time_.endTime().value() - time_.startTime().value(), VSMALL)
        << " % of this run)" << nl << endl;
}


// ************************************************************************* //
