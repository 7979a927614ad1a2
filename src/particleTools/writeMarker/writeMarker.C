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

#include "writeMarker.H"
#include "OSspecific.H"
#include "IFstream.H"
#include "OFstream.H"
#include "dictionary.H"

#include <fcntl.h>
#include <unistd.h>

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

const Foam::word Foam::writeMarker::markerName("writeComplete");


// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

// Flush a file (or folder) to disk; power loss must not leave the marker
// on disk before the data it lists
void syncToDisk(const Foam::fileName& path)
{
    const int fd = ::open(path.c_str(), O_RDONLY);
    if (fd >= 0)
    {
        ::fsync(fd);
        ::close(fd);
    }
}

} // End anonymous namespace


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::writeMarker::listFiles
(
    const fileName& root,
    const fileName& rel,
    DynamicList<fileName>& files
)
{
    const fileName dir(rel.empty() ? root : root/rel);

    fileNameList names(readDir(dir, fileName::FILE, false, false));
    Foam::sort(names);
    for (const fileName& f : names)
    {
        files.append(rel.empty() ? f : rel/f);
    }

    fileNameList dirs(readDir(dir, fileName::DIRECTORY, false, false));
    Foam::sort(dirs);
    for (const fileName& d : dirs)
    {
        listFiles(root, rel.empty() ? d : rel/d, files);
    }
}


Foam::List<Foam::writeMarker::fileEntry> Foam::writeMarker::readMarker
(
    const word& timeName
) const
{
    const fileName path(time_.path()/timeName/"uniform"/markerName);
    IFstream is(path);
    const dictionary dict(is);
    return dict.get<List<fileEntry>>("files");
}


Foam::stringList Foam::writeMarker::verify(const word& timeName) const
{
    DynamicList<string> problems;
    for (const fileEntry& e : readMarker(timeName))
    {
        const fileName rel(timeName/e.first());
        const off_t size = fileSize(time_.path()/rel, false);
        if (size < 0)
        {
            problems.append(rel + " is missing");
        }
        else if (int64_t(size) != e.second())
        {
            problems.append
            (
                rel + " has " + Foam::name(int64_t(size)) + " bytes, "
              + Foam::name(e.second()) + " were written"
            );
        }
    }
    return stringList(std::move(problems));
}


Foam::word Foam::writeMarker::lastComplete() const
{
    const instantList times(time_.times());
    const word start(time_.timeName());

    for (label i = times.size() - 1; i >= 0; --i)
    {
        const word& t = times[i].name();
        if (t == start || times[i].value() > time_.value())
        {
            continue;
        }
        if (isFile(time_.path()/t/"uniform"/markerName))
        {
            if (verify(t).empty())
            {
                return t;
            }
        }
        else if (i == 0 && !isDir(time_.path()/t/"uniform"))
        {
            // The initial state of the case
            return t;
        }
    }
    return word::null;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::writeMarker::writeMarker(const Time& runTime)
:
    time_(runTime)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::writeMarker::found(const Time& runTime)
{
    return isFile(runTime.timePath()/"uniform"/markerName);
}


void Foam::writeMarker::check() const
{
    const word start(time_.timeName());
    const fileName marker(start/"uniform"/markerName);

    DynamicList<string> problems;
    word last;
    if (found(time_))
    {
        problems.append(verify(start));
        if (problems.empty())
        {
            return;
        }
        last = lastComplete();
    }
    else
    {
        last = lastComplete();
        const bool earlierMarked =
            !last.empty() && isFile(time_.path()/last/"uniform"/markerName);

        if (!isDir(time_.path()/start/"uniform") && !earlierMarked)
        {
            // A new run from its initial state
            return;
        }

        problems.append("no " + marker + ": the write did not finish");

        // What the last complete write had that this one lacks
        if (earlierMarked)
        {
            for (const fileEntry& e : readMarker(last))
            {
                const fileName rel(start/e.first());
                const off_t size = fileSize(time_.path()/rel, false);
                if (size < 0)
                {
                    problems.append(rel + " is missing");
                }
                else if (size == 0)
                {
                    problems.append(rel + " is empty");
                }
            }
        }
    }

    FatalErrorInFunction
        << "time folder " << time_.timePath() << " is incomplete, a run"
        << " stopped while writing it (killed, out of time, power loss):"
        << nl;
    for (const string& p : problems)
    {
        FatalError<< "    " << p.c_str() << nl;
    }
    if (last.empty())
    {
        FatalError
            << "There is no complete time folder before it: start the run"
            << " again from its initial state." << nl;
    }
    else
    {
        FatalError
            << "The last complete time is " << last << ": remove "
            << start << " (rm -r " << time_.timePath() << ") to continue"
            << " from " << last << " with startFrom latestTime, or set"
            << " startFrom startTime; startTime " << last << ";" << nl;
    }
    FatalError<< exit(FatalError);
}


void Foam::writeMarker::write() const
{
    const fileName dir(time_.timePath());
    const fileName uniformDir(dir/"uniform");
    const fileName marker(uniformDir/markerName);

    DynamicList<fileName> files;
    listFiles(dir, fileName::null, files);

    List<fileEntry> entries(files.size());
    label n = 0;
    for (const fileName& f : files)
    {
        if (f == fileName("uniform")/markerName)
        {
            continue;
        }
        syncToDisk(dir/f);
        entries[n++] = fileEntry(f, int64_t(fileSize(dir/f, false)));
    }
    entries.setSize(n);

    mkDir(uniformDir);
    const fileName tmp(marker + ".tmp");
    {
        OFstream os(tmp);
        os  << "FoamFile\n{\n"
            << "    version     2.0;\n"
            << "    format      ascii;\n"
            << "    class       dictionary;\n"
            << "    location    " << (time_.timeName()/"uniform") << ";\n"
            << "    object      " << markerName << ";\n"
            << "}\n\n"
            << "// The files of this time folder and their sizes in bytes,"
            << " written last:\n"
            << "// a restart refuses the folder if it lacks this file or"
            << " one listed here\n\n";
        os.writeEntry("files", entries);
        if (!os.good())
        {
            FatalErrorInFunction
                << "cannot write " << tmp << exit(FatalError);
        }
    }
    syncToDisk(tmp);
    if (!mv(tmp, marker))
    {
        FatalErrorInFunction
            << "cannot rename " << tmp << " to " << marker
            << exit(FatalError);
    }
    syncToDisk(uniformDir);
}


// ************************************************************************* //
