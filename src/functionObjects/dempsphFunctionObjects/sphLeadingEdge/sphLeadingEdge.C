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
#include "cellLinkedList.H"
#include "SortableList.H"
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
    writeHeaderValue(os, "minNeighbours", minNeighbours_);
    writeHeaderValue(os, "radius", radius_);
    writeCommented(os, "Time");
    writeTabbed(os, "front");
    writeTabbed(os, "nParticles");
    writeTabbed(os, "nAhead");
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
    offset_(0),
    minNeighbours_(0),
    radius_(0)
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
    minNeighbours_ = dict.lookupOrDefault<label>("minNeighbours", 0);
    radius_ = dict.lookupOrDefault<scalar>("radius", 0);
    if (minNeighbours_ < 0)
    {
        FatalIOErrorInFunction(dict)
            << "entry 'minNeighbours' must be >= 0, got " << minNeighbours_
            << exit(FatalIOError);
    }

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

    const pointField& x = fluid.positions();
    const label n = x.size();
    scalarField s(n);
    forAll(x, i)
    {
        s[i] = (x[i] - origin_) & direction_;
    }

    // Furthest particle first; the first one with enough neighbours is
    // the front (usually the very first: spray is rare)
    scalar front = -GREAT;
    label nAhead = 0;
    if (minNeighbours_ == 0)
    {
        front = n ? max(s) : -GREAT;
    }
    else if (n)
    {
        const scalar r = radius_ > 0 ? radius_ : 1.5*fluid.dx();
        if (r > fluid.kernel().support())
        {
            FatalErrorInFunction
                << "radius " << r << " of " << name() << " is beyond the"
                << " kernel support " << fluid.kernel().support()
                << exit(FatalError);
        }
        const cellLinkedList& cll = fluid.cellList();
        const labelList order(sortedOrder(s));
        for (label k = n - 1; k >= 0; --k)
        {
            const label i = order[k];
            label count = 0;
            cll.forAllWithin
            (
                x,
                x[i],
                r,
                [&](const label j, const vector&, const scalar)
                {
                    if (j != i)
                    {
                        ++count;
                    }
                }
            );
            if (count >= minNeighbours_)
            {
                front = s[i];
                break;
            }
            ++nAhead;
        }
    }
    if (n)
    {
        front += offset_ + (halfSpacing_ ? 0.5*fluid.dx() : 0);
    }

    if (Pstream::master())
    {
        writeCurrentTime(file());
        file()
            << tab << front << tab << fluid.size() << tab << nAhead << nl;
    }

    return true;
}


// ************************************************************************* //
