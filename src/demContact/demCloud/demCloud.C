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

#include "demCloud.H"
#include "cloudGravity.H"
#include "gatherList.H"
#include "checkKeywords.H"
#include "mathematicalConstants.H"
#include "clockTime.H"
#include "cpuTime.H"
#include <algorithm>
#include <cmath>

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(demCloud, 0);
}

Foam::label Foam::demCloud::minParallelSize(1000);


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::demCloud::readModels()
{
    const dictionary& md = dict_.subDict("materials");
    DynamicList<demMaterial> mats;
    for (const entry& e : md)
    {
        if (!e.isDict())
        {
            FatalIOErrorInFunction(md)
                << "entry '" << e.keyword() << "' of 'materials' must be a"
                << " dictionary { E ..; nu ..; e ..; mu ..; rho ..; }" << nl
                << exit(FatalIOError);
        }
        mats.append(demMaterial(e.keyword(), e.dict()));
    }
    if (mats.empty())
    {
        FatalIOErrorInFunction(md)
            << "no materials given" << nl << exit(FatalIOError);
    }
    materials_.transfer(mats);
    speciesNames_.setSize(materials_.size());
    forAll(materials_, i)
    {
        speciesNames_[i] = materials_[i].name();
    }

    normal_ = normalContactModel::New(dict_);
    damping_ = dampingModel::New(dict_);
    tangential_ = tangentialContactModel::New(dict_);
    rolling_ = rollingResistanceModel::New(dict_);
    pairs_.reset
    (
        new contactPropertyTable(materials_, dict_, normal_(), damping_())
    );

    wallMaterial_.setSize(walls_.size());
    forAll(walls_, walli)
    {
        wallMaterial_[walli] = speciesIndex(walls_[walli].materialName());
        if (wallMaterial_[walli] < 0)
        {
            FatalIOErrorInFunction(dict_)
                << "wall '" << walls_[walli].name() << "' has material '"
                << walls_[walli].materialName() << "' (entry 'material' in "
                << "constant/wallProperties), which is not among the"
                << " 'materials' " << speciesNames_ << nl
                << exit(FatalIOError);
        }
    }

    writeVTK_ = dict_.lookupOrDefault<Switch>("writeVTK", true);
}


void Foam::demCloud::readGravity()
{
    g_ = cloudGravity(time_, "grains");
}


void Foam::demCloud::readInjectionAndRemoval()
{
    // Injectors
    const dictionary* injPtr = dict_.findDict("injection");
    if (injPtr)
    {
        for (const entry& e : *injPtr)
        {
            if (!e.isDict())
            {
                FatalIOErrorInFunction(*injPtr)
                    << "entry '" << e.keyword() << "' of 'injection' must"
                    << " be a dictionary" << nl << exit(FatalIOError);
            }
            injectors_.append
            (
                demInjectionModel::New
                (
                    e.keyword(), e.dict(), time_, materials_
                ).ptr()
            );
        }
    }

    // Domain: given, or the walls and the injection regions plus 10 %
    if (dict_.found("domain"))
    {
        const dictionary& dd = dict_.subDict("domain");
        checkKeywords(dd, "domain", wordList({"min", "max"}));
        domain_ = boundBox(dd.get<point>("min"), dd.get<point>("max"));
    }
    else
    {
        boundBox bb(boundBox::invertedBox);
        scalar dMax = 0;
        for (const triSurfaceWall& w : walls_)
        {
            bb.add(w.bounds());
        }
        for (const demInjectionModel& inj : injectors_)
        {
            bb.add(inj.bounds());
            dMax = max(dMax, inj.dMax());
        }
        if (bb.empty())
        {
            domain_ = boundBox::greatBox;
        }
        else
        {
            domain_ = bb;
            domain_.inflate(0.1);
            domain_.min() -= vector::uniform(2*dMax);
            domain_.max() += vector::uniform(2*dMax);
        }
    }

    // Removal zones
    zones_.reset(new particleRemovalZones(dict_, time_));
}


Foam::label Foam::demCloud::append
(
    const label id,
    const point& x,
    const vector& U,
    const vector& omega,
    const scalar d,
    const scalar rho,
    const label species
)
{
    id_.append(id);
    x_.append(x);
    U_.append(U);
    omega_.append(omega);
    d_.append(d);
    rho_.append(rho);
    mass_.append(rho*constant::mathematical::pi/6*pow3(d));
    species_.append(species);
    F_.append(Zero);
    T_.append(Zero);
    fExt_.append(Zero);
    Uh_.append(U);
    omegah_.append(omega);
    Upred_.append(U);
    omegaPred_.append(omega);
    history_.append();
    nextId_ = max(nextId_, id + 1);
    rebuild_ = true;
    return id;
}


void Foam::demCloud::gather(const labelUList& order)
{
    gatherList(id_, order);
    gatherList(x_, order);
    gatherList(U_, order);
    gatherList(omega_, order);
    gatherList(d_, order);
    gatherList(rho_, order);
    gatherList(mass_, order);
    gatherList(species_, order);
    gatherList(F_, order);
    gatherList(T_, order);
    gatherList(fExt_, order);
    gatherList(Uh_, order);
    gatherList(omegah_, order);
    gatherList(Upred_, order);
    gatherList(omegaPred_, order);
    history_.gather(order);
}


void Foam::demCloud::rebuildNeighbours(const scalar fraction)
{
    const clockTime timer;
    const bool parallel = size() >= minParallelSize;

    // Storage reordered by cell (neighbours close in memory)
    lists_.setCutoff(d_);
    if (size())
    {
        const labelList order(lists_.cellOrder(x_));
        gather(order);
    }
    lists_.build(x_, d_, id_, fraction, parallel);
    history_.remap(lists_.start(), lists_.neighbours(), id_, nextId_, parallel);

    rebuild_ = false;
    rebuildTime_ += timer.elapsedTime();
}


void Foam::demCloud::inject()
{
    DynamicList<point> newX;
    DynamicList<scalar> newD;
    DynamicList<label> newS;

    for (demInjectionModel& inj : injectors_)
    {
        newX.clear();
        newD.clear();
        newS.clear();
        inj.inject(x_, d_, walls_, newX, newD, newS);
        forAll(newX, k)
        {
            append
            (
                nextId_, newX[k], inj.U0(), Zero, newD[k],
                materials_[newS[k]].rho(), newS[k]
            );
            ledger_->recordFed(newS[k], mass_.last());
        }
    }
}


void Foam::demCloud::remove()
{
    const label n = size();
    const particleRemovalZones& zones = *zones_;
    if (n >= minParallelSize)
    {
        zones.flag(x_, zoneOf_);
    }
    else
    {
        zoneOf_.setSize(n);
        for (label i = 0; i < n; ++i)
        {
            zoneOf_[i] = zones.zoneOf(x_[i]);
        }
    }

    DynamicList<label>& keep = keep_;
    keep.clear();
    label nOut = 0;
    for (label i = 0; i < n; ++i)
    {
        label slot = zoneOf_[i];
        if (slot < 0 && !domain_.contains(x_[i]))
        {
            slot = zones.outOfDomain();
            // Where and how fast: an opening or a leak in the walls
            if (nOut++ < 10)
            {
                Info<< "grains: particle " << id_[i]
                    << " left the domain at " << x_[i] << " with U "
                    << U_[i] << " at time " << time_.timeName() << endl;
            }
        }

        if (slot < 0)
        {
            keep.append(i);
        }
        else
        {
            ledger_->recordRemoved(slot, species_[i], mass_[i]);
        }
    }

    if (keep.size() < n)
    {
        gather(keep);
        rebuild_ = true;
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::demCloud::demCloud(const Time& runTime, const wallList& walls)
:
    demCloud
    (
        runTime,
        walls,
        IOdictionary
        (
            IOobject
            (
                "demProperties",
                runTime.constant(),
                runTime,
                IOobject::MUST_READ,
                IOobject::NO_WRITE,
                false
            )
        )
    )
{}


Foam::demCloud::demCloud
(
    const Time& runTime,
    const wallList& walls,
    const dictionary& dict
)
:
    regIOobject
    (
        IOobject
        (
            "grains",
            runTime.timeName(),
            runTime,
            IOobject::NO_READ,
            IOobject::AUTO_WRITE
        )
    ),
    time_(runTime),
    walls_(walls),
    dict_(dict),
    materials_(),
    speciesNames_(),
    normal_(),
    damping_(),
    tangential_(),
    rolling_(),
    pairs_(),
    wallMaterial_(),
    g_(Zero),
    nextId_(0),
    lists_(dict, walls),
    history_(),
    integrator_(dict),
    rebuild_(true),
    injectors_(),
    domain_(boundBox::greatBox),
    zones_(),
    ledger_(),
    zoneOf_(),
    nPairContacts_(0),
    nWallContacts_(0),
    evolveTime_(0),
    rebuildTime_(0),
    evolveCpuTime_(0),
    nParticleSteps_(0),
    writeVTK_(true),
    vtk_(runTime, "grains")
{
    readModels();
    readGravity();
    readInjectionAndRemoval();
    readState();

    // Mass books: continued from the start time, or opened with the
    // grains present
    ledger_.reset
    (
        new particleMassLedger(runTime, name(), speciesNames_,
            zones_->slotNames())
    );
    if (!ledger_->restarted())
    {
        forAll(x_, i)
        {
            ledger_->recordInitial(species_[i], mass_[i]);
        }
    }

    Info<< "Grains: " << size() << " particles, materials " << speciesNames_
        << ", " << injectors_.size() << " injectors, domain " << domain_
        << nl << endl;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::label Foam::demCloud::speciesIndex(const word& name) const
{
    return speciesNames_.find(name);
}


Foam::label Foam::demCloud::removalZoneIndex(const word& name) const
{
    return ledger_->findSlot(name);
}


Foam::List<Foam::scalarList> Foam::demCloud::removedMass() const
{
    const particleMassLedger& books = *ledger_;
    List<scalarList> m(books.slots().size(), scalarList(materials_.size()));
    forAll(m, sloti)
    {
        forAll(m[sloti], s)
        {
            m[sloti][s] = books.removed(sloti, s).mass();
        }
    }
    return m;
}


Foam::List<Foam::labelList> Foam::demCloud::removedNumber() const
{
    const particleMassLedger& books = *ledger_;
    List<labelList> num(books.slots().size(), labelList(materials_.size()));
    forAll(num, sloti)
    {
        forAll(num[sloti], s)
        {
            num[sloti][s] = books.removed(sloti, s).count();
        }
    }
    return num;
}


Foam::label Foam::demCloud::addParticle
(
    const point& x,
    const vector& U,
    const vector& omega,
    const scalar d,
    const label species
)
{
    if (species < 0 || species >= materials_.size())
    {
        FatalErrorInFunction
            << "species " << species << " out of range 0.."
            << materials_.size() - 1 << exit(FatalError);
    }
    const scalar rho = materials_[species].rho();
    if (!(rho > 0) || !(d > 0))
    {
        FatalErrorInFunction
            << "grain of material '" << speciesNames_[species]
            << "' needs rho > 0 and d > 0, got " << rho << ", " << d
            << exit(FatalError);
    }
    return append(nextId_, x, U, omega, d, rho, species);
}


Foam::scalar Foam::demCloud::kineticEnergy() const
{
    scalar ke = 0;
    forAll(x_, i)
    {
        ke += 0.5*mass_[i]*(magSqr(U_[i]) + 0.1*sqr(d_[i])*magSqr(omega_[i]));
    }
    return ke;
}


Foam::vector Foam::demCloud::linearMomentum() const
{
    vector p(Zero);
    forAll(x_, i)
    {
        p += mass_[i]*U_[i];
    }
    return p;
}


Foam::vector Foam::demCloud::angularMomentum() const
{
    vector L(Zero);
    forAll(x_, i)
    {
        L += mass_[i]*(x_[i] ^ U_[i]) + (0.1*mass_[i]*sqr(d_[i]))*omega_[i];
    }
    return L;
}


Foam::scalar Foam::demCloud::contactsPerParticle() const
{
    return size() ? scalar(2*nPairContacts_ + nWallContacts_)/size() : 0;
}


Foam::scalar Foam::demCloud::maxDeltaT() const
{
    return integrator_.maxDeltaT(*this);
}


void Foam::demCloud::evolve()
{
    const scalar Dt = time_.deltaTValue();
    if (!(Dt > 0))
    {
        return;
    }

    clockTime timer;
    cpuTime cpuTimer;

    inject();

    integrator_.setSteps(Dt, integrator_.stableDeltaT(*this));
    const label nSub = integrator_.nSubCycles();

    // The moving walls' frames at the sub-steps, once for all grains
    for (const triSurfaceWall& w : walls_)
    {
        w.prepareSubSteps(nSub);
    }

    if (size() || rebuild_)
    {
        const demIntegrator::grainFields f
        {
            x_, U_, omega_, Uh_, omegah_, Upred_, omegaPred_,
            F_, T_, fExt_, mass_, d_, g_
        };
        label nPair = 0;
        label nWall = 0;
        integrator_.subCycle
        (
            f,
            size(),
            lists_.valid(size()),
            rebuild_,
            size() >= minParallelSize,
            [this](const label i, const scalar fraction)
            {
                return lists_.movedTooFar(i, x_[i], fraction);
            },
            [this](const scalar fraction)
            {
                rebuildNeighbours(fraction);
            },
            [this]
            (
                const label i, const scalar dt, const scalar fraction,
                label& np, label& nw
            )
            {
                particleForce(i, dt, fraction, np, nw);
            },
            nPair,
            nWall
        );
        nPairContacts_ = nPair/2;
        nWallContacts_ = nWall;
    }
    nParticleSteps_ += scalar(size())*nSub;

    remove();

    evolveTime_ += timer.elapsedTime();
    evolveCpuTime_ += cpuTimer.elapsedCpuTime();
}


Foam::scalar Foam::demCloud::particleStepsPerSecond() const
{
    return evolveTime_ > 0 ? nParticleSteps_/evolveTime_ : 0;
}


Foam::scalar Foam::demCloud::particleStepsPerCpuSecond() const
{
    return evolveCpuTime_ > 0 ? nParticleSteps_/evolveCpuTime_ : 0;
}


bool Foam::demCloud::writeData(Ostream&) const
{
    return true;
}


// ************************************************************************* //
