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

#include "particleMassFlow.H"
#include "sphCloud.H"
#include "demCloud.H"
#include "addToRunTimeSelectionTable.H"
#include "IFstream.H"
#include "OFstream.H"
#include "OSspecific.H"

#include <limits>

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace functionObjects
{
    defineTypeNameAndDebug(particleMassFlow, 0);
    addToRunTimeSelectionTable(functionObject, particleMassFlow, dictionary);
}
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

const Foam::particleMassLedger*
Foam::functionObjects::particleMassFlow::ledger(const label cloudi) const
{
    return time_.findObject<particleMassLedger>
    (
        particleMassLedger::registryName(cloudNames_[cloudi])
    );
}


bool Foam::functionObjects::particleMassFlow::tally
(
    const label cloudi,
    const particleMassLedger& books,
    scalarList& mass,
    labelList& count
) const
{
    const word& name = cloudNames_[cloudi];

    // Compensated sums, as in the books
    List<particleMassLedger::account> sums(books.species().size());

    if (const sphCloud* fluidPtr = time_.findObject<sphCloud>(name))
    {
        // One species
        const scalarField& m = fluidPtr->mass();
        for (const scalar mi : m)
        {
            sums[0].add(mi);
        }
    }
    else if (const demCloud* grainsPtr = time_.findObject<demCloud>(name))
    {
        const demCloud& grains = *grainsPtr;

        // Species of the cloud to species of the books, by name
        const wordList& names = grains.speciesNames();
        labelList toBooks(names.size());
        forAll(names, s)
        {
            toBooks[s] = books.findSpecies(names[s]);
        }

        const scalarField& m = grains.mass();
        const labelUList& species = grains.species();
        forAll(m, i)
        {
            const label s = toBooks[species[i]];
            if (s < 0)
            {
                FatalErrorInFunction
                    << "species " << names[species[i]] << " of cloud "
                    << name << " is not in its books " << books.species()
                    << exit(FatalError);
            }
            sums[s].add(m[i]);
        }
    }
    else
    {
        return false;
    }

    mass.setSize(sums.size());
    count.setSize(sums.size());
    forAll(sums, s)
    {
        mass[s] = sums[s].mass();
        count[s] = sums[s].count();
    }
    return true;
}


void Foam::functionObjects::particleMassFlow::initialise()
{
    initialised_ = true;

    DynamicList<label> groupCloud;
    DynamicList<label> groupSpecies;
    hasLedger_.setSize(cloudNames_.size());

    forAll(cloudNames_, cloudi)
    {
        const particleMassLedger* booksPtr = ledger(cloudi);
        hasLedger_[cloudi] = booksPtr;
        if (!booksPtr)
        {
            if
            (
                time_.foundObject<regIOobject>(cloudNames_[cloudi])
            )
            {
                WarningInFunction
                    << name() << ": cloud " << cloudNames_[cloudi]
                    << " keeps no mass ledger ("
                    << particleMassLedger::registryName(cloudNames_[cloudi])
                    << "): it is not logged" << endl;
            }
            else
            {
                Info<< type() << ' ' << name() << ": no cloud "
                    << cloudNames_[cloudi] << " in this case" << endl;
            }
            continue;
        }
        forAll(booksPtr->species(), s)
        {
            if
            (
                speciesNames_.empty()
             || speciesNames_.found(booksPtr->species()[s])
            )
            {
                groupCloud.append(cloudi);
                groupSpecies.append(s);
            }
        }
    }
    groupCloud_.transfer(groupCloud);
    groupSpecies_.transfer(groupSpecies);

    // Purity terms
    purityGroup_ = -1;
    puritySlot_ = -1;
    purityOfGroups_.clear();
    forAll(groupCloud_, g)
    {
        const particleMassLedger& books = *ledger(groupCloud_[g]);
        const word& s = books.species()[groupSpecies_[g]];
        if (s == puritySpecies_ && purityGroup_ < 0)
        {
            purityGroup_ = g;
            puritySlot_ = books.findSlot(purityZone_);
        }
    }
    if (purityGroup_ >= 0 && puritySlot_ >= 0)
    {
        const label cloudi = groupCloud_[purityGroup_];
        const particleMassLedger& books = *ledger(cloudi);
        for (const word& s : purityOf_)
        {
            const label si = books.findSpecies(s);
            if (si < 0)
            {
                purityOfGroups_.clear();
                break;
            }
            forAll(groupCloud_, g)
            {
                if (groupCloud_[g] == cloudi && groupSpecies_[g] == si)
                {
                    purityOfGroups_.append(g);
                }
            }
        }
    }
    if (purityOfGroups_.empty())
    {
        purityGroup_ = -1;
        Info<< type() << ' ' << name() << ": no purity column (needs species "
            << puritySpecies_ << ' ' << purityOf_ << " and zone "
            << purityZone_ << " in one cloud)" << endl;
    }

    if (!Pstream::master() || !writeToFile())
    {
        return;
    }

    // Headers
    OFstream& os = file();
    writeHeader(os, "Particle mass balance of the clouds " + name());
    writeHeader
    (
        os,
        "masses in g (cumulative), rates in g/s over the last "
      + Foam::name(window_) + " s, purity in %"
    );
    writeHeader
    (
        os,
        "balance: initial + fed = inDrum + removed in all zones;"
        " imbalance = inDrum - (initial + fed - removed)"
    );
    writeCommented(os, "Time");

    countsFilePtr_ = createFile("counts");
    OFstream& cs = countsFilePtr_();
    writeHeader(cs, "Particle numbers of the clouds " + name());
    writeHeader(cs, "balance: initial + fed = inDrum + removed in all zones");
    writeCommented(cs, "Time");

    forAll(groupCloud_, g)
    {
        const particleMassLedger& books = *ledger(groupCloud_[g]);
        const word& s = books.species()[groupSpecies_[g]];
        writeTabbed(os, s + "_initial");
        writeTabbed(os, s + "_fed");
        writeTabbed(os, s + "_inDrum");
        writeTabbed(cs, "n_" + s + "_initial");
        writeTabbed(cs, "n_" + s + "_fed");
        writeTabbed(cs, "n_" + s + "_inDrum");
        for (const word& z : books.slots())
        {
            writeTabbed(os, s + "_" + z);
            writeTabbed(cs, "n_" + s + "_" + z);
        }
        writeTabbed(os, s + "_fed_rate");
        for (const word& z : books.slots())
        {
            writeTabbed(os, s + "_" + z + "_rate");
        }
        writeTabbed(os, s + "_imbalance");
    }
    if (purityGroup_ >= 0)
    {
        writeTabbed(os, "purity_" + puritySpecies_ + "_" + purityZone_);
    }
    os  << endl;
    cs  << endl;
}


Foam::scalarList Foam::functionObjects::particleMassFlow::cumulative() const
{
    DynamicList<scalar> values;
    forAll(groupCloud_, g)
    {
        const particleMassLedger& books = *ledger(groupCloud_[g]);
        const label s = groupSpecies_[g];
        values.append(1000*books.fed(s).mass());
        forAll(books.slots(), z)
        {
            values.append(1000*books.removed(z, s).mass());
        }
    }
    return scalarList(std::move(values));
}


Foam::scalarList Foam::functionObjects::particleMassFlow::rates
(
    const scalarList& values
)
{
    const scalar t = time_.value();
    const scalar tol = 1e-9*max(window_, SMALL);

    // The reference sample: the newest one at least a window old, or the
    // oldest one (the first window of a run); older ones are dropped
    label ref = 0;
    forAll(sampleTimes_, j)
    {
        if (sampleTimes_[j] <= t - window_ + tol)
        {
            ref = j;
        }
    }
    if (ref > 0)
    {
        const label n = sampleTimes_.size();
        for (label j = ref; j < n; ++j)
        {
            sampleTimes_[j - ref] = sampleTimes_[j];
            sampleValues_[j - ref].transfer(sampleValues_[j]);
        }
        sampleTimes_.setSize(n - ref);
        sampleValues_.setSize(n - ref);
    }

    scalarList r(values.size(), Zero);
    if
    (
        sampleTimes_.size()
     && sampleValues_[0].size() == values.size()
     && t - sampleTimes_[0] > tol
    )
    {
        const scalar dt = t - sampleTimes_[0];
        forAll(values, i)
        {
            r[i] = (values[i] - sampleValues_[0][i])/dt;
        }
    }

    sampleTimes_.append(t);
    sampleValues_.append(values);

    return r;
}


Foam::fileName Foam::functionObjects::particleMassFlow::samplesFile
(
    const word& timeName
) const
{
    return time_.path()/timeName/"uniform"/"functionObjects"
        /(name() + ".samples");
}


void Foam::functionObjects::particleMassFlow::writeSamples() const
{
    if (!Pstream::master())
    {
        return;
    }

    // Full precision (the function-object state dictionary is written at
    // the case's precision): a restart continues the very same window
    const fileName file(samplesFile(time_.timeName()));
    mkDir(file.path());
    OFstream os(file);
    os.precision(17);
    IOobject::writeBanner(os);
    os.writeEntry("sampleTimes", scalarList(sampleTimes_));
    os.writeEntry("sampleValues", List<scalarList>(sampleValues_));
    IOobject::writeEndDivider(os);
}


bool Foam::functionObjects::particleMassFlow::readSamples()
{
    const fileName file(samplesFile(time_.timeName()));
    if (!isFile(file))
    {
        return false;
    }

    IFstream is(file);
    const dictionary dict(is);
    const scalarList times(dict.get<scalarList>("sampleTimes"));
    const List<scalarList> values(dict.get<List<scalarList>>("sampleValues"));
    if (times.size() != values.size())
    {
        FatalIOErrorInFunction(dict)
            << "sampleTimes and sampleValues differ in size"
            << exit(FatalIOError);
    }

    sampleTimes_.clear();
    sampleValues_.clear();
    forAll(times, j)
    {
        sampleTimes_.append(times[j]);
        sampleValues_.append(values[j]);
    }
    return true;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::functionObjects::particleMassFlow::particleMassFlow
(
    const word& name,
    const Time& runTime,
    const dictionary& dict
)
:
    stateFunctionObject(name, runTime),
    writeFile(time_, name, "massFlow", dict),
    cloudNames_({"fluid", "grains"}),
    speciesNames_(),
    window_(1),
    purityZone_("SRZ"),
    puritySpecies_("PET"),
    purityOf_({"PET", "PP"}),
    initialised_(false),
    groupCloud_(),
    groupSpecies_(),
    hasLedger_(),
    purityGroup_(-1),
    puritySlot_(-1),
    purityOfGroups_(),
    countsFilePtr_(),
    sampleTimes_(),
    sampleValues_()
{
    read(dict);

    // Samples of the rate window written with the start time
    readSamples();
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::functionObjects::particleMassFlow::read(const dictionary& dict)
{
    stateFunctionObject::read(dict);
    writeFile::read(dict);

    cloudNames_ = dict.lookupOrDefault<wordList>
    (
        "clouds", wordList({"fluid", "grains"})
    );
    speciesNames_ = dict.lookupOrDefault<wordList>("species", wordList());
    window_ = dict.lookupOrDefault<scalar>("window", 1);
    if (!(window_ > 0))
    {
        FatalIOErrorInFunction(dict)
            << "entry 'window' must be > 0, got " << window_
            << exit(FatalIOError);
    }

    const dictionary purityDict(dict.subOrEmptyDict("purity"));
    purityZone_ = purityDict.lookupOrDefault<word>("zone", "SRZ");
    puritySpecies_ = purityDict.lookupOrDefault<word>("species", "PET");
    purityOf_ = purityDict.lookupOrDefault<wordList>
    (
        "of", wordList({"PET", "PP"})
    );

    initialised_ = false;

    return true;
}


bool Foam::functionObjects::particleMassFlow::execute()
{
    if (time_.writeTime() && initialised_ && groupCloud_.size())
    {
        writeSamples();
    }
    return true;
}


bool Foam::functionObjects::particleMassFlow::write()
{
    if (!initialised_)
    {
        initialise();
    }
    if (groupCloud_.empty())
    {
        return true;
    }

    // In-drum mass and number per cloud and species
    List<scalarList> inMass(cloudNames_.size());
    List<labelList> inCount(cloudNames_.size());
    forAll(cloudNames_, cloudi)
    {
        // (lists stay empty for a cloud that is absent)
        if (hasLedger_[cloudi])
        {
            tally(cloudi, *ledger(cloudi), inMass[cloudi], inCount[cloudi]);
        }
    }

    const scalarList values(cumulative());
    const scalarList r(rates(values));

    if (!Pstream::master() || !writeToFile())
    {
        return true;
    }

    const scalar nan = std::numeric_limits<scalar>::quiet_NaN();

    OFstream& os = file();
    OFstream& cs = countsFilePtr_();
    writeCurrentTime(os);
    writeCurrentTime(cs);

    label col = 0;
    forAll(groupCloud_, g)
    {
        const label cloudi = groupCloud_[g];
        const particleMassLedger& books = *ledger(cloudi);
        const label s = groupSpecies_[g];

        const bool present = inMass[cloudi].size();
        const scalar mIn = present ? inMass[cloudi][s] : nan;
        const label nIn = present ? inCount[cloudi][s] : -1;

        os  << tab << 1000*books.initial(s).mass()
            << tab << 1000*books.fed(s).mass()
            << tab << 1000*mIn;
        cs  << tab << books.initial(s).count()
            << tab << books.fed(s).count()
            << tab << nIn;
        forAll(books.slots(), z)
        {
            os  << tab << 1000*books.removed(z, s).mass();
            cs  << tab << books.removed(z, s).count();
        }
        for (label k = 0; k <= books.slots().size(); ++k)
        {
            os  << tab << r[col++];
        }
        os  << tab << 1000*(mIn - books.expectedMass(s));
    }

    if (purityGroup_ >= 0)
    {
        const particleMassLedger& books = *ledger(groupCloud_[purityGroup_]);
        const scalar m =
            books.removed(puritySlot_, groupSpecies_[purityGroup_]).mass();
        scalar total = 0;
        for (const label g : purityOfGroups_)
        {
            total += books.removed(puritySlot_, groupSpecies_[g]).mass();
        }
        os  << tab << (total > 0 ? 100*m/total : nan);
    }

    os  << endl;
    cs  << endl;

    if (time_.writeTime())
    {
        writeSamples();
    }

    return true;
}


bool Foam::functionObjects::particleMassFlow::end()
{
    if (!initialised_)
    {
        return true;
    }

    Info<< type() << ' ' << name() << ": mass balance at t = "
        << time_.timeName() << nl;
    forAll(cloudNames_, cloudi)
    {
        if (!hasLedger_[cloudi])
        {
            continue;
        }
        const particleMassLedger& books = *ledger(cloudi);
        scalarList mass;
        labelList count;
        const bool present = tally(cloudi, books, mass, count);
        books.report(Info);
        if (present)
        {
            forAll(books.species(), s)
            {
                Info<< "    " << cloudNames_[cloudi] << ' '
                    << books.species()[s] << ": in drum " << mass[s]
                    << " kg (" << count[s] << "), books "
                    << books.expectedMass(s) << " kg ("
                    << books.expectedCount(s) << ')' << nl;
            }
        }
    }
    Info<< endl;

    return true;
}


// ************************************************************************* //
