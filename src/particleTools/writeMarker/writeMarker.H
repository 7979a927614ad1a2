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
    Foam::writeMarker

Description
    Completion marker of the time folders the solver writes, so that a
    run killed while writing (SIGKILL, power loss, a batch queue's time
    limit) never restarts from a half-written folder.

    After runTime.write() has written a time folder, write() lists every
    file in it with its size, flushes them to disk (fsync) and writes the
    list last, as <time>/uniform/writeComplete (under a temporary name,
    then renamed).  At start-up, check() accepts the start folder if its
    marker is there and every listed file has its size; a folder that a
    run wrote (it has uniform/, or an earlier folder has a marker) but
    that has no marker, or whose files do not match it, is refused with
    a FatalError that names the missing or truncated files and the last
    complete time to continue from.  A start folder without uniform/ and
    without complete folders before it is the initial state of a new run
    (user input, hand-made or from a script) and is accepted as it is.

    found() tells the clouds whether their start folder was written by a
    run: then every restart field is mandatory (nothing is defaulted).

Usage
    \verbatim
    writeMarker marker(runTime);
    marker.check();                 // before any cloud reads its restart
    while (runTime.run())
    {
        ...
        runTime.write();
        if (runTime.writeTime())
        {
            marker.write();
        }
    }
    \endverbatim

SourceFiles
    writeMarker.C

\*---------------------------------------------------------------------------*/

#ifndef writeMarker_H
#define writeMarker_H

#include "Time.H"
#include "Tuple2.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                         Class writeMarker Declaration
\*---------------------------------------------------------------------------*/

class writeMarker
{
public:

    // Public Typedefs

        //- A file of a time folder (path relative to it) and its size
        typedef Tuple2<fileName, int64_t> fileEntry;


private:

    // Private Data

        //- Time
        const Time& time_;


    // Private Member Functions

        //- Files under the folder root/rel, relative to root, sorted
        static void listFiles
        (
            const fileName& root,
            const fileName& rel,
            DynamicList<fileName>& files
        );

        //- The files listed by the marker of time folder timeName
        List<fileEntry> readMarker(const word& timeName) const;

        //- Files of a marked time folder that are missing or differ in
        //  size from its marker; empty if the folder is complete
        stringList verify(const word& timeName) const;

        //- The latest complete time before the start time; the first
        //  time of the case if it is an initial state; empty if none
        word lastComplete() const;


public:

    //- Name of the marker file in <time>/uniform
    static const word markerName;


    // Constructors

        //- Construct for the run's Time
        explicit writeMarker(const Time& runTime);

        //- No copy construct
        writeMarker(const writeMarker&) = delete;

        //- No copy assignment
        void operator=(const writeMarker&) = delete;


    // Member Functions

        //- Whether the current time folder has its marker (was written
        //  completely by a run)
        static bool found(const Time& runTime);

        //- Refuse (FatalError) a start folder that a run left incomplete
        void check() const;

        //- Mark the time folder just written as complete: flush its
        //  files to disk, then write the marker listing them
        void write() const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
