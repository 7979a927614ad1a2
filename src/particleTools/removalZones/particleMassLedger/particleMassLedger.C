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

#include "particleMassLedger.H"
#include "IOdictionary.H"
#include "OFstream.H"
#include "OSspecific.H"
#include "writeMarker.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(particleMassLedger, 0);
}

const Foam::word Foam::particleMassLedger::fileName("massLedger");


// * * * * * * * * * * * * * * Static Member Functions * * * * * * * * * * * //

Foam::word Foam::particleMassLedger::registryName(const word& cloudName)
{
    return cloudName + ":" + fileName;
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::particleMassLedger::readAccounts
(
    const dictionary& dict,
    const wordList& fileSpecies,
    List<account>& accounts
)
{
    const scalarList mass(dict.get<scalarList>("mass"));
    const labelList count(dict.get<labelList>("count"));

    if (mass.size() != fileSpecies.size() || count.size() != mass.size())
    {
        FatalIOErrorInFunction(dict)
            << "entries 'mass' and 'count' must have one value per species "
            << fileSpecies << ", got " << mass.size() << " and "
            << count.size() << exit(FatalIOError);
    }

    forAll(fileSpecies, i)
    {
        const label speciesi = findSpecies(fileSpecies[i]);
        if (speciesi >= 0)
        {
            accounts[speciesi].set(mass[i], count[i]);
        }
    }
}


void Foam::particleMassLedger::writeAccounts
(
    Ostream& os,
    const List<account>& accounts
) const
{
    scalarList mass(accounts.size());
    labelList count(accounts.size());
    forAll(accounts, i)
    {
        mass[i] = accounts[i].mass();
        count[i] = accounts[i].count();
    }
    os.writeEntry("mass", mass);
    os.writeEntry("count", count);
}


bool Foam::particleMassLedger::readBooks()
{
    IOobject io
    (
        fileName,
        time_.timeName(),
        cloudName_,
        time_,
        IOobject::MUST_READ,
        IOobject::NO_WRITE,
        false
    );

    // Only the start time itself: books of an earlier time would not
    // match the particles
    if (!io.typeHeaderOk<IOdictionary>(true, false))
    {
        // A folder written by a run has the books of every cloud in it
        if
        (
            writeMarker::found(time_)
         && isDir(time_.timePath()/cloudName_)
        )
        {
            FatalIOError
            (
                FUNCTION_NAME, __FILE__, __LINE__, io.objectPath()
            )   << "mass books " << io.objectPath() << " of cloud "
                << cloudName_ << " are missing or unreadable"
                << exit(FatalIOError);
        }
        return false;
    }

    const IOdictionary dict(io);

    const wordList fileSpecies(dict.get<wordList>("species"));
    forAll(fileSpecies, i)
    {
        if (findSpecies(fileSpecies[i]) < 0)
        {
            FatalIOErrorInFunction(dict)
                << "species '" << fileSpecies[i] << "' of the books is not"
                << " a species of cloud " << cloudName_ << " " << species_
                << exit(FatalIOError);
        }
    }

    readAccounts(dict.subDict("initial"), fileSpecies, initial_);
    readAccounts(dict.subDict("fed"), fileSpecies, fed_);

    // Removal slots are matched by name: a zone added since starts empty,
    // the books of a zone dropped since are reported and dropped
    const dictionary& removedDict = dict.subDict("removed");
    for (const entry& dEntry : removedDict)
    {
        if (!dEntry.isDict())
        {
            continue;
        }
        const label sloti = findSlot(dEntry.keyword());
        if (sloti >= 0)
        {
            readAccounts(dEntry.dict(), fileSpecies, removed_[sloti]);
        }
        else
        {
            WarningInFunction
                << "removal zone '" << dEntry.keyword() << "' of "
                << io.objectPath() << " is no longer a zone of "
                << cloudName_ << ": its books are dropped" << endl;
        }
    }

    return true;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::particleMassLedger::particleMassLedger
(
    const Time& runTime,
    const word& cloudName,
    const wordList& species,
    const wordList& slots
)
:
    regIOobject
    (
        IOobject
        (
            registryName(cloudName),
            runTime.timeName(),
            cloudName,
            runTime,
            IOobject::NO_READ,
            IOobject::AUTO_WRITE
        )
    ),
    time_(runTime),
    cloudName_(cloudName),
    species_(species),
    slots_(slots),
    initial_(species.size()),
    fed_(species.size()),
    removed_(slots.size(), List<account>(species.size())),
    restarted_(false)
{
    if (species_.empty())
    {
        FatalErrorInFunction
            << "cloud " << cloudName_ << ": a ledger needs species"
            << exit(FatalError);
    }
    if (slots_.empty())
    {
        FatalErrorInFunction
            << "cloud " << cloudName_ << ": a ledger needs removal slots"
            << " (at least " << "outOfDomain)" << exit(FatalError);
    }

    restarted_ = readBooks();
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::label Foam::particleMassLedger::findSpecies(const word& name) const
{
    return species_.find(name);
}


Foam::label Foam::particleMassLedger::findSlot(const word& name) const
{
    return slots_.find(name);
}


Foam::scalar Foam::particleMassLedger::suppliedMass
(
    const label speciesi
) const
{
    return initial_[speciesi].mass() + fed_[speciesi].mass();
}


Foam::label Foam::particleMassLedger::suppliedCount
(
    const label speciesi
) const
{
    return initial_[speciesi].count() + fed_[speciesi].count();
}


Foam::scalar Foam::particleMassLedger::removedMass
(
    const label speciesi
) const
{
    scalar m = 0;
    forAll(removed_, sloti)
    {
        m += removed_[sloti][speciesi].mass();
    }
    return m;
}


Foam::label Foam::particleMassLedger::removedCount
(
    const label speciesi
) const
{
    label n = 0;
    forAll(removed_, sloti)
    {
        n += removed_[sloti][speciesi].count();
    }
    return n;
}


Foam::scalar Foam::particleMassLedger::expectedMass
(
    const label speciesi
) const
{
    return suppliedMass(speciesi) - removedMass(speciesi);
}


Foam::label Foam::particleMassLedger::expectedCount
(
    const label speciesi
) const
{
    return suppliedCount(speciesi) - removedCount(speciesi);
}


void Foam::particleMassLedger::clear()
{
    initial_ = account();
    fed_ = account();
    forAll(removed_, sloti)
    {
        removed_[sloti] = account();
    }
}


void Foam::particleMassLedger::report(Ostream& os) const
{
    forAll(species_, speciesi)
    {
        os  << "    " << cloudName_ << ' ' << species_[speciesi]
            << ": initial " << initial_[speciesi].mass()
            << " kg, fed " << fed_[speciesi].mass() << " kg, removed";
        forAll(slots_, sloti)
        {
            os  << ' ' << slots_[sloti] << ' '
                << removed_[sloti][speciesi].mass();
        }
        os  << " kg" << nl;
    }
}


bool Foam::particleMassLedger::writeData(Ostream& os) const
{
    // Full precision: a restart must continue the books exactly
    const int oldPrecision = os.precision(17);

    os.writeEntry("cloud", cloudName_);
    os.writeEntry("species", species_);
    os.writeEntry("slots", slots_);
    os  << nl;

    os.beginBlock("initial");
    writeAccounts(os, initial_);
    os.endBlock() << nl;

    os.beginBlock("fed");
    writeAccounts(os, fed_);
    os.endBlock() << nl;

    os.beginBlock("removed");
    forAll(slots_, sloti)
    {
        os.beginBlock(slots_[sloti]);
        writeAccounts(os, removed_[sloti]);
        os.endBlock();
    }
    os.endBlock();

    os.precision(oldPrecision);

    return os.good();
}


bool Foam::particleMassLedger::writeObject
(
    IOstream::streamFormat,
    IOstream::versionNumber,
    IOstream::compressionType,
    const bool
) const
{
    const IOobject io
    (
        fileName,
        time_.timeName(),
        cloudName_,
        time_,
        IOobject::NO_READ,
        IOobject::NO_WRITE,
        false
    );

    mkDir(io.path());

    // Always ASCII: a small dictionary for people and foamDictionary
    OFstream os(io.objectPath());
    if (!os.good() || !io.writeHeader(os, IOdictionary::typeName))
    {
        WarningInFunction
            << "cannot write " << io.objectPath() << endl;
        return false;
    }

    writeData(os);
    IOobject::writeEndDivider(os);

    return os.good();
}


// ************************************************************************* //
