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

#include "leadingEdge.H"
#include "sphCloud.H"
#include "demCloud.H"
#include "cellLinkedList.H"
#include "SortableList.H"
#include "addToRunTimeSelectionTable.H"
#include <algorithm>

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace functionObjects
{
    defineTypeNameAndDebug(leadingEdge, 0);
    addToRunTimeSelectionTable(functionObject, leadingEdge, dictionary);

    // The two function objects it replaces, for existing cases
    addNamedToRunTimeSelectionTable
    (
        functionObject, leadingEdge, dictionary, particleFront
    );
    addNamedToRunTimeSelectionTable
    (
        functionObject, leadingEdge, dictionary, sphLeadingEdge
    );
}
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

bool Foam::functionObjects::leadingEdge::distances()
{
    dist_.clear();

    if (time_.foundObject<demCloud>(cloudName_))
    {
        if (minNeighbours_ > 0)
        {
            FatalErrorInFunction
                << name() << ": minNeighbours is for a fluid, " << cloudName_
                << " is a demCloud" << exit(FatalError);
        }
        const demCloud& c = time_.lookupObject<demCloud>(cloudName_);
        const pointField& x = c.positions();
        const scalarField& d = c.d();
        forAll(x, i)
        {
            dist_.append(((x[i] - origin_) & direction_) + 0.5*d[i]);
        }
        return true;
    }
    if (time_.foundObject<sphCloud>(cloudName_))
    {
        const sphCloud& c = time_.lookupObject<sphCloud>(cloudName_);
        const pointField& x = c.positions();
        forAll(x, i)
        {
            dist_.append((x[i] - origin_) & direction_);
        }
        return true;
    }
    return false;
}


Foam::scalar Foam::functionObjects::leadingEdge::fluidFront
(
    const sphCloud& fluid,
    label& nAhead
) const
{
    const scalar r = radius_ > 0 ? radius_ : 1.5*fluid.dx();
    if (r > fluid.kernel().support())
    {
        FatalErrorInFunction
            << "radius " << r << " of " << name() << " is beyond the"
            << " kernel support " << fluid.kernel().support()
            << exit(FatalError);
    }

    // Furthest particle first; the first one with enough neighbours is
    // the front (usually the very first: spray is rare)
    const pointField& x = fluid.positions();
    const cellLinkedList& cll = fluid.cellList();
    const labelList order(sortedOrder(dist_));
    for (label k = order.size() - 1; k >= 0; --k)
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
            return dist_[i];
        }
        ++nAhead;
    }
    return -GREAT;
}


void Foam::functionObjects::leadingEdge::writeFileHeader(Ostream& os)
{
    writeHeader(os, "Leading edge of cloud " + cloudName_);
    writeHeaderValue(os, "direction", direction_);
    writeHeaderValue(os, "origin", origin_);
    writeHeaderValue(os, "minNeighbours", minNeighbours_);
    writeHeaderValue(os, "radius", radius_);
    writeCommented(os, "Time");
    writeTabbed(os, "front");
    writeTabbed(os, "front_q" + Foam::name(quantile_));
    writeTabbed(os, "nParticles");
    writeTabbed(os, "nAhead");
    os  << endl;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::functionObjects::leadingEdge::leadingEdge
(
    const word& name,
    const Time& runTime,
    const dictionary& dict
)
:
    timeFunctionObject(name, runTime),
    writeFile
    (
        time_,
        name,
        dict.getOrDefault<word>
        (
            "fileName", dict.getOrDefault<word>("type", typeName)
        ),
        dict
    ),
    cloudName_("fluid"),
    direction_(1, 0, 0),
    origin_(Zero),
    quantile_(1),
    halfSpacing_(true),
    offset_(0),
    minNeighbours_(0),
    radius_(0),
    warned_(false),
    dist_()
{
    read(dict);
    writeFileHeader(file());
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::functionObjects::leadingEdge::read(const dictionary& dict)
{
    timeFunctionObject::read(dict);
    writeFile::read(dict);

    cloudName_ = dict.getOrDefault<word>("cloud", "fluid");
    direction_ = dict.getOrDefault<vector>("direction", vector(1, 0, 0));
    if (mag(direction_) < SMALL)
    {
        FatalIOErrorInFunction(dict)
            << "entry 'direction' must be non-zero, got " << direction_
            << exit(FatalIOError);
    }
    direction_ /= mag(direction_);
    origin_ = dict.getOrDefault<point>("origin", Zero);
    quantile_ = dict.getOrDefault<scalar>("quantile", 1);
    if (!(quantile_ > 0 && quantile_ <= 1))
    {
        FatalIOErrorInFunction(dict)
            << "entry 'quantile' must be in (0, 1], got " << quantile_
            << exit(FatalIOError);
    }
    halfSpacing_ = dict.getOrDefault<Switch>("halfSpacing", true);
    offset_ = dict.getOrDefault<scalar>("offset", 0);
    minNeighbours_ = dict.getOrDefault<label>("minNeighbours", 0);
    radius_ = dict.getOrDefault<scalar>("radius", 0);
    if (minNeighbours_ < 0)
    {
        FatalIOErrorInFunction(dict)
            << "entry 'minNeighbours' must be >= 0, got " << minNeighbours_
            << exit(FatalIOError);
    }

    return true;
}


bool Foam::functionObjects::leadingEdge::execute()
{
    return true;
}


bool Foam::functionObjects::leadingEdge::write()
{
    if (!distances())
    {
        if (!warned_)
        {
            WarningInFunction
                << "no cloud " << cloudName_ << " registered, nothing"
                << " written by " << name() << endl;
            warned_ = true;
        }
        return true;
    }
    const label n = dist_.size();
    if (!n)
    {
        return true;
    }

    // The fluid's offset is the same for all its particles: added to the
    // front and the quantile
    const sphCloud* fluidPtr = time_.findObject<sphCloud>(cloudName_);
    const scalar offset =
        offset_ + (fluidPtr && halfSpacing_ ? 0.5*fluidPtr->dx() : 0);

    label nAhead = 0;
    const scalar front =
    (
        fluidPtr && minNeighbours_ > 0
      ? fluidFront(*fluidPtr, nAhead)
      : *std::max_element(dist_.begin(), dist_.end())
    ) + offset;

    // q-quantile: the distance that a fraction q of the particles do not
    // exceed
    const label k =
        min(n - 1, max(label(0), label(std::ceil(quantile_*n)) - 1));
    std::nth_element(dist_.begin(), dist_.begin() + k, dist_.end());
    const scalar frontQ = dist_[k] + offset;

    if (Pstream::master())
    {
        writeCurrentTime(file());
        file()
            << tab << front << tab << frontQ << tab << n << tab << nAhead
            << endl;
    }
    return true;
}


// ************************************************************************* //
