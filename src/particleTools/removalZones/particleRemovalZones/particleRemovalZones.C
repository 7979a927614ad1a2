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

#include "particleRemovalZones.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

const Foam::word Foam::particleRemovalZones::dictName("removeZones");

const Foam::word Foam::particleRemovalZones::aliasName("removalZones");

const Foam::word Foam::particleRemovalZones::outOfDomainName("outOfDomain");


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::particleRemovalZones::read
(
    const dictionary& zonesDict,
    const Time& runTime
)
{
    DynamicList<word> names;
    for (const entry& dEntry : zonesDict)
    {
        if (!dEntry.isDict())
        {
            FatalIOErrorInFunction(zonesDict)
                << "entry '" << dEntry.keyword() << "' of " << dictName
                << " must be a zone dictionary"
                << " (for example { type box; min (..); max (..); })"
                << exit(FatalIOError);
        }
        if (dEntry.keyword() == outOfDomainName)
        {
            FatalIOErrorInFunction(zonesDict)
                << "zone name '" << outOfDomainName << "' is reserved for"
                << " particles leaving the domain" << exit(FatalIOError);
        }

        zones_.append(particleRegion::New(dEntry.dict(), runTime));
        names.append(dEntry.keyword());
    }

    bounds_.setSize(zones_.size());
    forAll(zones_, zonei)
    {
        bounds_[zonei] = zones_[zonei].bounds();
    }

    names.append(outOfDomainName);
    slotNames_.transfer(names);
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::particleRemovalZones::particleRemovalZones()
:
    zones_(),
    bounds_(),
    slotNames_(1, outOfDomainName)
{}


Foam::particleRemovalZones::particleRemovalZones
(
    const dictionary& cloudDict,
    const Time& runTime
)
:
    particleRemovalZones()
{
    // 'removalZones' is accepted for 'removeZones'
    const word key
    (
        !cloudDict.found(dictName) && cloudDict.found(aliasName)
      ? aliasName
      : dictName
    );
    const dictionary* zonesDictPtr = cloudDict.findDict(key);
    if (zonesDictPtr)
    {
        read(*zonesDictPtr, runTime);
    }
    else if (cloudDict.found(key))
    {
        FatalIOErrorInFunction(cloudDict)
            << "entry '" << key << "' must be a dictionary of zones"
            << exit(FatalIOError);
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::wordList Foam::particleRemovalZones::names() const
{
    return wordList(SubList<word>(slotNames_, zones_.size()));
}


Foam::label Foam::particleRemovalZones::flag
(
    const UList<point>& points,
    labelList& zone
) const
{
    const label n = points.size();
    zone.setSize(n);

    if (zones_.empty())
    {
        zone = -1;
        return 0;
    }

    label nFlagged = 0;

    #pragma omp parallel for schedule(static) reduction(+:nFlagged)
    for (label i = 0; i < n; ++i)
    {
        zone[i] = zoneOf(points[i]);
        if (zone[i] >= 0)
        {
            ++nFlagged;
        }
    }

    return nFlagged;
}


// ************************************************************************* //
