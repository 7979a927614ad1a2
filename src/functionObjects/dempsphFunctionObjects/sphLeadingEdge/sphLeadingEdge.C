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

#include "sphLeadingEdge.H"
#include "sphCloud.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace functionObjects
{
    defineTypeNameAndDebug(sphLeadingEdge, 0);

    addToRunTimeSelectionTable
    (
        functionObject,
        sphLeadingEdge,
        dictionary
    );
}
}


// * * * * * * * * * * * * * Protected Member Functions  * * * * * * * * * * //

void Foam::functionObjects::sphLeadingEdge::writeFileHeader(Ostream& os)
{
    writeHeader(os, "Leading edge of SPH cloud " + cloudName_);
    writeHeaderValue(os, "direction", direction_);
    writeHeaderValue(os, "origin", origin_);
    writeCommented(os, "Time");
    writeTabbed(os, "front");
    writeTabbed(os, "nParticles");
    os  << nl;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::functionObjects::sphLeadingEdge::sphLeadingEdge
(
    const word& name,
    const Time& runTime,
    const dictionary& dict
)
:
    timeFunctionObject(name, runTime),
    writeFile(time_, name, typeName, dict),
    cloudName_("fluid"),
    direction_(1, 0, 0),
    origin_(Zero),
    halfSpacing_(false),
    offset_(0)
{
    read(dict);
    writeFileHeader(file());
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::functionObjects::sphLeadingEdge::read(const dictionary& dict)
{
    timeFunctionObject::read(dict);
    writeFile::read(dict);

    cloudName_ = dict.lookupOrDefault<word>("cloud", "fluid");
    direction_ = dict.lookupOrDefault<vector>("direction", vector(1, 0, 0));
    if (mag(direction_) < SMALL)
    {
        FatalIOErrorInFunction(dict)
            << "entry 'direction' must be non-zero, got " << direction_
            << exit(FatalIOError);
    }
    direction_ /= mag(direction_);
    origin_ = dict.lookupOrDefault<point>("origin", Zero);
    halfSpacing_ = dict.lookupOrDefault<Switch>("halfSpacing", false);
    offset_ = dict.lookupOrDefault<scalar>("offset", 0);

    return true;
}


bool Foam::functionObjects::sphLeadingEdge::execute()
{
    return true;
}


bool Foam::functionObjects::sphLeadingEdge::write()
{
    if (!time_.foundObject<sphCloud>(cloudName_))
    {
        WarningInFunction
            << "no SPH cloud " << cloudName_ << " registered, nothing written"
            << endl;
        return false;
    }
    const sphCloud& fluid = time_.lookupObject<sphCloud>(cloudName_);

    scalar front = -GREAT;
    for (const point& p : fluid.positions())
    {
        front = max(front, (p - origin_) & direction_);
    }
    if (fluid.size())
    {
        front += offset_ + (halfSpacing_ ? 0.5*fluid.dx() : 0);
    }

    if (Pstream::master())
    {
        writeCurrentTime(file());
        file() << tab << front << tab << fluid.size() << nl;
    }

    return true;
}


// ************************************************************************* //
