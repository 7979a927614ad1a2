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

Function
    Foam::grainsFile, Foam::readGrainsField

Description
    The restart files of the grains, <time>/grains/<name> of the start
    time: grainsFile() their IOobject (MUST_READ, unregistered),
    readGrainsField() reads one of n entries into a list if it is present
    (FatalError on a size mismatch); a mandatory one (a restart from a
    folder written by a run, where nothing may be defaulted) must be there
    (FatalIOError naming the file).

SourceFiles
    grainsIO.H

\*---------------------------------------------------------------------------*/

#ifndef grainsIO_H
#define grainsIO_H

#include "Time.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

//- IOobject of the restart file 'name' of the grains at the start time
inline IOobject grainsFile(const Time& runTime, const word& name)
{
    return IOobject
    (
        name,
        runTime.timeName(),
        "grains",
        runTime,
        IOobject::MUST_READ,
        IOobject::NO_WRITE,
        false
    );
}


//- Read the restart file 'name' of n entries into f, if present; a
//  mandatory file must be present
template<class IOType, class ListType>
bool readGrainsField
(
    const Time& runTime,
    const word& name,
    const label n,
    ListType& f,
    const bool mandatory = false
)
{
    IOobject io(grainsFile(runTime, name));
    if (!io.template typeHeaderOk<IOType>(true))
    {
        if (mandatory)
        {
            FatalIOError
            (
                FUNCTION_NAME, __FILE__, __LINE__, io.objectPath()
            )   << "restart field " << io.objectPath() << " of the grains"
                << " is missing or unreadable" << exit(FatalIOError);
        }
        return false;
    }
    IOType field(io);
    if (field.size() != n)
    {
        FatalErrorInFunction
            << "size " << field.size() << " of " << io.objectPath()
            << " does not match the " << n << " entries expected" << nl
            << exit(FatalError);
    }
    f = field;
    return true;
}

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
