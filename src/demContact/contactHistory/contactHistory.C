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

#include "contactHistory.H"
#include "gatherList.H"
#include "grainsIO.H"
#include "vectorIOField.H"
#include "labelIOList.H"
#include <algorithm>

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

const Foam::label Foam::contactHistory::nWallSlots;


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::contactHistory::append()
{
    for (label s = 0; s < nWallSlots; ++s)
    {
        wallSlotWall_.append(-1);
        wallSlotNormal_.append(Zero);
        wallSlotXi_.append(Zero);
    }
}


void Foam::contactHistory::gather(const labelUList& order)
{
    gatherList(wallSlotWall_, order, nWallSlots);
    gatherList(wallSlotNormal_, order, nWallSlots);
    gatherList(wallSlotXi_, order, nWallSlots);
}


void Foam::contactHistory::remap
(
    const labelUList& start,
    const labelUList& nbr,
    const labelUList& ids,
    const label nextId,
    const bool parallel
)
{
    // Old springs, keyed by global ids
    labelList oldStart;
    labelList oldOwner;
    labelList oldPartner;
    vectorField oldXi;
    oldStart.transfer(start_);
    oldOwner.transfer(ownerId_);
    oldPartner.transfer(partnerId_);
    oldXi.transfer(pairXi_);

    labelList idToOld(nextId, -1);
    forAll(oldOwner, k)
    {
        if (oldOwner[k] >= 0 && oldOwner[k] < nextId)
        {
            idToOld[oldOwner[k]] = k;
        }
    }

    const label n = ids.size();
    start_ = start;
    ownerId_ = ids;
    partnerId_.setSize(nbr.size());
    pairXi_.setSize(nbr.size());

    #pragma omp parallel for schedule(static) if(parallel)
    for (label i = 0; i < n; ++i)
    {
        const label b = start_[i];
        const label e = start_[i + 1];
        for (label k = b; k < e; ++k)
        {
            partnerId_[k] = ids[nbr[k]];
            pairXi_[k] = Zero;
        }

        // Springs of the old lists (both sorted by partner id: merge)
        const label oi = (ids[i] < idToOld.size() ? idToOld[ids[i]] : -1);
        if (oi < 0 || oi + 1 >= oldStart.size())
        {
            continue;
        }
        label a = oldStart[oi];
        const label aEnd = oldStart[oi + 1];
        for (label k = b; k < e && a < aEnd; ++k)
        {
            while (a < aEnd && oldPartner[a] < partnerId_[k])
            {
                ++a;
            }
            if (a < aEnd && oldPartner[a] == partnerId_[k])
            {
                pairXi_[k] = oldXi[a];
            }
        }
    }
}


void Foam::contactHistory::read(const Time& runTime, const bool mandatory)
{
    // Wall springs: all three files or none
    labelList ww(wallSlotWall_);
    vectorField wn(wallSlotNormal_);
    vectorField wx(wallSlotXi_);
    if
    (
        readGrainsField<labelIOList>
        (runTime, "wallContactWall", ww.size(), ww, mandatory)
     && readGrainsField<vectorIOField>
        (runTime, "wallContactNormal", wn.size(), wn, mandatory)
     && readGrainsField<vectorIOField>
        (runTime, "wallContactXi", wx.size(), wx, mandatory)
    )
    {
        wallSlotWall_ = ww;
        wallSlotNormal_ = wn;
        wallSlotXi_ = wx;
    }

    // Pair springs: (owner id, partner id, spring), sorted into the
    // owner-keyed CSR that remap() takes over
    IOobject ownIO(grainsFile(runTime, "contactOwner"));
    if (!ownIO.typeHeaderOk<labelIOList>(true))
    {
        if (mandatory)
        {
            FatalIOError
            (
                FUNCTION_NAME, __FILE__, __LINE__, ownIO.objectPath()
            )   << "contact springs " << ownIO.objectPath() << " missing"
                << " or unreadable" << exit(FatalIOError);
        }
        return;
    }
    labelList owner;
    owner = labelIOList(ownIO);
    labelList partner(owner.size());
    vectorField xi(owner.size());
    readGrainsField<labelIOList>
    (
        runTime, "contactPartner", owner.size(), partner, true
    );
    readGrainsField<vectorIOField>(runTime, "contactXi", owner.size(), xi, true);

    // Order by (owner, partner)
    labelList order(identity(owner.size()));
    std::sort
    (
        order.begin(), order.end(),
        [&](const label a, const label b)
        {
            return
                owner[a] < owner[b]
             || (owner[a] == owner[b] && partner[a] < partner[b]);
        }
    );

    DynamicList<label> owners;
    DynamicList<label> start;
    partnerId_.setSize(order.size());
    pairXi_.setSize(order.size());
    forAll(order, k)
    {
        const label o = owner[order[k]];
        if (owners.empty() || owners.last() != o)
        {
            owners.append(o);
            start.append(k);
        }
        partnerId_[k] = partner[order[k]];
        pairXi_[k] = xi[order[k]];
    }
    start.append(order.size());
    ownerId_.transfer(owners);
    start_.transfer(start);
}


bool Foam::contactHistory::write
(
    const Time& runTime,
    IOstream::streamFormat fmt,
    IOstream::versionNumber ver,
    IOstream::compressionType cmp,
    const bool valid
) const
{
    auto io = [&](const word& name)
    {
        return IOobject
        (
            name, runTime.timeName(), "grains", runTime,
            IOobject::NO_READ, IOobject::NO_WRITE, false
        );
    };

    bool ok = true;
    ok = labelIOList(io("wallContactWall"), wallSlotWall_)
        .writeObject(fmt, ver, cmp, valid) && ok;
    ok = vectorIOField(io("wallContactNormal"), wallSlotNormal_)
        .writeObject(fmt, ver, cmp, valid) && ok;
    ok = vectorIOField(io("wallContactXi"), wallSlotXi_)
        .writeObject(fmt, ver, cmp, valid) && ok;

    // Pair springs that are loaded
    DynamicList<label> owner, partner;
    DynamicField<vector> xi;
    forAll(ownerId_, o)
    {
        for (label k = start_[o]; k < start_[o + 1]; ++k)
        {
            if (magSqr(pairXi_[k]) > 0)
            {
                owner.append(ownerId_[o]);
                partner.append(partnerId_[k]);
                xi.append(pairXi_[k]);
            }
        }
    }
    ok = labelIOList(io("contactOwner"), owner)
        .writeObject(fmt, ver, cmp, valid) && ok;
    ok = labelIOList(io("contactPartner"), partner)
        .writeObject(fmt, ver, cmp, valid) && ok;
    ok = vectorIOField(io("contactXi"), xi)
        .writeObject(fmt, ver, cmp, valid) && ok;

    return ok;
}


// ************************************************************************* //
