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
#include "checkKeywords.H"
#include "uniformDimensionedFields.H"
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

const Foam::label Foam::demCloud::nWallSlots;

Foam::label Foam::demCloud::minParallelSize(1000);


// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace Foam
{

//- Keep the entries of 'order' (blocks of stride) in that order
template<class ListType>
static void gatherList
(
    ListType& f,
    const labelUList& order,
    const label stride = 1
)
{
    typedef typename ListType::value_type T;
    List<T> tmp(order.size()*stride);
    forAll(order, k)
    {
        for (label s = 0; s < stride; ++s)
        {
            tmp[k*stride + s] = f[order[k]*stride + s];
        }
    }
    f.setSize(tmp.size());
    forAll(tmp, i)
    {
        f[i] = tmp[i];
    }
}

} // End namespace Foam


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

    DynamicList<label> moving;
    forAll(walls_, walli)
    {
        if (walls_[walli].moving())
        {
            moving.append(walli);
        }
    }
    movingWalls_.transfer(moving);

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

    // Gravity: constant/g, as OpenFOAM's solvers (zero if absent)
    g_ = Zero;
    if (time_.foundObject<uniformDimensionedVectorField>("g"))
    {
        g_ = time_.lookupObject<uniformDimensionedVectorField>("g").value();
    }
    else
    {
        IOobject gIO
        (
            "g",
            time_.constant(),
            time_,
            IOobject::MUST_READ,
            IOobject::NO_WRITE,
            false
        );
        if (gIO.typeHeaderOk<uniformDimensionedVectorField>(true))
        {
            g_ = uniformDimensionedVectorField(gIO).value();
        }
    }

    subCycle_ = dict_.lookupOrDefault<Switch>("subCycle", true);
    rayleighFraction_ = dict_.lookupOrDefault<scalar>("rayleighFraction", 0.2);
    nStepsPerContact_ = dict_.lookupOrDefault<scalar>("nStepsPerContact", 25);
    maxOuterDeltaT_ = dict_.lookupOrDefault<scalar>("maxDeltaT", VGREAT);
    skinFactor_ = dict_.lookupOrDefault<scalar>("neighbourSkin", 0.25);
    writeVTK_ = dict_.lookupOrDefault<Switch>("writeVTK", true);

    if (!(rayleighFraction_ > 0) || !(nStepsPerContact_ > 0))
    {
        FatalIOErrorInFunction(dict_)
            << "entries 'rayleighFraction' and 'nStepsPerContact' must be"
            << " > 0, got " << rayleighFraction_ << ", "
            << nStepsPerContact_ << nl << exit(FatalIOError);
    }
    if (!(skinFactor_ > 0))
    {
        FatalIOErrorInFunction(dict_)
            << "entry 'neighbourSkin' must be > 0, got " << skinFactor_ << nl
            << exit(FatalIOError);
    }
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
                new demInjector(e.keyword(), e.dict(), time_, materials_)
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
        for (const demInjector& inj : injectors_)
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
    for (label s = 0; s < nWallSlots; ++s)
    {
        wallSlotWall_.append(-1);
        wallSlotNormal_.append(Zero);
        wallSlotXi_.append(Zero);
    }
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
    gatherList(wallSlotWall_, order, nWallSlots);
    gatherList(wallSlotNormal_, order, nWallSlots);
    gatherList(wallSlotXi_, order, nWallSlots);
}


bool Foam::demCloud::movedTooFar
(
    const label i,
    const scalar fraction
) const
{
    const scalar limitSqr = sqr(0.5*skinFactor_*(cutoff_/(1 + skinFactor_)));
    if (magSqr(x_[i] - x0_[i]) > limitSqr)
    {
        return true;
    }

    const label nMoving = movingWalls_.size();
    for (label k = 0; k < nMoving; ++k)
    {
        const point pb(walls_[movingWalls_[k]].bodyPoint(x_[i], fraction));
        if (magSqr(pb - xBody0_[i*nMoving + k]) > limitSqr)
        {
            return true;
        }
    }
    return false;
}


void Foam::demCloud::buildWallCandidates(const scalar fraction)
{
    const label n = size();
    const scalar skin = skinFactor_*(cutoff_/(1 + skinFactor_));
    const label nMoving = movingWalls_.size();

    wallCandStart_.setSize(n + 1);
    wallCandWall_.clear();
    wallCandFace_.clear();
    xBody0_.setSize(n*nMoving);

    DynamicList<label> faces;
    for (label i = 0; i < n; ++i)
    {
        wallCandStart_[i] = wallCandFace_.size();
        label k = 0;
        forAll(walls_, walli)
        {
            const triSurfaceWall& w = walls_[walli];
            const point pb(w.bodyPoint(x_[i], fraction));
            if (w.moving())
            {
                xBody0_[i*nMoving + k++] = pb;
            }
            faces.clear();
            w.candidateFaces(pb, 0.5*d_[i] + skin, faces);

            // Triangle order: contacts are then found in the same order
            // whatever the superset (exact restarts)
            std::sort(faces.begin(), faces.end());
            for (const label f : faces)
            {
                wallCandWall_.append(walli);
                wallCandFace_.append(f);
            }
        }
    }
    wallCandStart_[n] = wallCandFace_.size();
}


void Foam::demCloud::rebuildNeighbours(const scalar fraction)
{
    const clockTime timer;
    const label n = size();
    ++nRebuilds_;

    // Old history, keyed by global ids
    labelList oldStart;
    labelList oldOwner;
    labelList oldPartner;
    vectorField oldXi;
    oldStart.transfer(nbrStart_);
    oldOwner.transfer(nbrOwnerId_);
    oldPartner.transfer(nbrPartnerId_);
    oldXi.transfer(pairXi_);

    labelList idToOld(nextId_, -1);
    forAll(oldOwner, k)
    {
        if (oldOwner[k] >= 0 && oldOwner[k] < nextId_)
        {
            idToOld[oldOwner[k]] = k;
        }
    }

    // Search radius: largest diameter plus the skin
    scalar dMax = 0;
    for (const scalar d : d_)
    {
        dMax = max(dMax, d);
    }
    if (dMax <= 0)
    {
        dMax = 1;
    }
    cutoff_ = (1 + skinFactor_)*dMax;

    cll_.setCellSize(cutoff_);

    // Reorder storage by cell (neighbours close in memory)
    if (n)
    {
        cll_.build(x_);
        const labelList order(cll_.sortedIndices());
        gather(order);
    }
    cll_.build(x_);
    nl_.build(cll_, x_, n, cutoff_);

    nbrStart_ = nl_.start();
    nbr_ = nl_.neighbours();
    nbrOwnerId_ = id_;
    nbrPartnerId_.setSize(nbr_.size());
    pairXi_.setSize(nbr_.size());

    #pragma omp parallel for schedule(static) if(n >= minParallelSize)
    for (label i = 0; i < n; ++i)
    {
        // Sum order of the contacts: by partner id
        const label b = nbrStart_[i];
        const label e = nbrStart_[i + 1];
        std::sort
        (
            nbr_.begin() + b,
            nbr_.begin() + e,
            [&](const label p, const label q) { return id_[p] < id_[q]; }
        );

        for (label k = b; k < e; ++k)
        {
            nbrPartnerId_[k] = id_[nbr_[k]];
            pairXi_[k] = Zero;
        }

        // Springs of the old lists (both sorted by partner id: merge)
        const label oi = (id_[i] < idToOld.size() ? idToOld[id_[i]] : -1);
        if (oi < 0 || oi + 1 >= oldStart.size())
        {
            continue;
        }
        label a = oldStart[oi];
        const label aEnd = oldStart[oi + 1];
        for (label k = b; k < e && a < aEnd; ++k)
        {
            while (a < aEnd && oldPartner[a] < nbrPartnerId_[k])
            {
                ++a;
            }
            if (a < aEnd && oldPartner[a] == nbrPartnerId_[k])
            {
                pairXi_[k] = oldXi[a];
            }
        }
    }

    buildWallCandidates(fraction);

    x0_ = x_;
    rebuild_ = false;
    rebuildTime_ += timer.elapsedTime();
}


Foam::scalar Foam::demCloud::stableDeltaT() const
{
    const label nSp = materials_.size();

    // Smallest diameter of each species, present or to be injected
    scalarList dMin(nSp, VGREAT);
    scalar vMax = 0;
    forAll(x_, i)
    {
        dMin[species_[i]] = min(dMin[species_[i]], d_[i]);
        vMax = max(vMax, mag(U_[i]));
    }
    for (const demInjector& inj : injectors_)
    {
        for (const label s : inj.species())
        {
            dMin[s] = min(dMin[s], inj.dMin());
        }
        vMax = max(vMax, mag(inj.U0()));
    }

    // Fastest wall point
    scalar vWall = 0;
    for (const triSurfaceWall& w : walls_)
    {
        if (w.moving() && w.active())
        {
            const pointField corners(w.bounds().points());
            for (const point& p : corners)
            {
                vWall = max(vWall, mag(w.velocity(p)));
            }
        }
    }

    // Largest relative impact speed (and a floor against zero)
    const scalar vRef = max(2*vMax + vWall, 1e-3);

    scalar dt = VGREAT;
    const contactPropertyTable& pairs = *pairs_;
    for (label s = 0; s < nSp; ++s)
    {
        if (dMin[s] >= VGREAT)
        {
            continue;
        }
        const demMaterial& ms = materials_[s];
        const scalar Rs = 0.5*dMin[s];
        const scalar mS = ms.rho()*constant::mathematical::pi/6*pow3(dMin[s]);

        dt = min(dt, rayleighFraction_*ms.rayleighTime(Rs));

        for (label t = 0; t < nSp; ++t)
        {
            if (dMin[t] >= VGREAT)
            {
                continue;
            }
            const scalar Rt = 0.5*dMin[t];
            const scalar mT =
                materials_[t].rho()*constant::mathematical::pi/6*pow3(dMin[t]);
            const scalar tc = normal_->contactTime
            (
                Rs*Rt/(Rs + Rt), mS*mT/(mS + mT), pairs(s, t).Estar, vRef
            );
            dt = min(dt, tc/nStepsPerContact_);
        }
        for (const label wm : wallMaterial_)
        {
            const scalar tc =
                normal_->contactTime(Rs, mS, pairs(s, wm).Estar, vRef);
            dt = min(dt, tc/nStepsPerContact_);
        }
    }

    return dt;
}


void Foam::demCloud::subCycle(const label nSub, const scalar dt)
{
    const label n = size();

    bool listsValid =
    (
        x0_.size() == n
     && nbrStart_.size() == n + 1
     && wallCandStart_.size() == n + 1
    );
    bool moved = rebuild_ || !listsValid;
    label nPair = 0;
    label nWall = 0;

    // One region for all the sub-steps: two barriers per step (after the
    // drift, after the forces), the rebuilds on one thread.  Each grain is
    // handled by the same thread in both loops (static schedule), so its
    // second half kick can follow its force directly; the others read the
    // mid-step and predicted velocities only.
    #pragma omp parallel if(n >= minParallelSize)
    {
        label myPair = 0;
        label myWall = 0;

        for (label s = 0; s < nSub; ++s)
        {
            const scalar fraction = scalar(s + 1)/nSub;

            // First half kick and drift; predicted end-of-step velocities
            #pragma omp for schedule(static) reduction(||:moved)
            for (label i = 0; i < n; ++i)
            {
                const scalar invM = 1/mass_[i];
                const scalar invI = 10/(mass_[i]*sqr(d_[i]));
                const vector a((F_[i] + fExt_[i])*invM + g_);
                const vector alpha(T_[i]*invI);

                Uh_[i] = U_[i] + (0.5*dt)*a;
                omegah_[i] = omega_[i] + (0.5*dt)*alpha;
                x_[i] += dt*Uh_[i];

                Upred_[i] = Uh_[i] + (0.5*dt)*a;
                omegaPred_[i] = omegah_[i] + (0.5*dt)*alpha;

                if (listsValid && !moved && movedTooFar(i, fraction))
                {
                    moved = true;
                }
            }

            const bool doRebuild = moved;
            #pragma omp barrier

            if (doRebuild)
            {
                #pragma omp single
                {
                    rebuildNeighbours(fraction);
                    moved = false;
                    listsValid = true;
                }
            }

            // Forces, then the second half kick
            const bool last = (s == nSub - 1);
            #pragma omp for schedule(static)
            for (label i = 0; i < n; ++i)
            {
                label np = 0, nw = 0;
                particleForce(i, dt, fraction, np, nw);
                if (last)
                {
                    myPair += np;
                    myWall += nw;
                }

                const scalar invM = 1/mass_[i];
                const scalar invI = 10/(mass_[i]*sqr(d_[i]));
                U_[i] = Uh_[i] + (0.5*dt)*((F_[i] + fExt_[i])*invM + g_);
                omega_[i] = omegah_[i] + (0.5*dt)*(T_[i]*invI);
            }
        }

        #pragma omp atomic
        nPair += myPair;
        #pragma omp atomic
        nWall += myWall;
    }

    nPairContacts_ = nPair/2;
    nWallContacts_ = nWall;
}


void Foam::demCloud::inject()
{
    DynamicList<point> newX;
    DynamicList<scalar> newD;
    DynamicList<label> newS;

    for (demInjector& inj : injectors_)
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
    cll_(1),
    nl_(),
    nbrStart_(),
    nbr_(),
    nbrOwnerId_(),
    nbrPartnerId_(),
    x0_(),
    skinFactor_(0.25),
    cutoff_(1),
    rebuild_(true),
    nRebuilds_(0),
    wallCandStart_(),
    wallCandWall_(),
    wallCandFace_(),
    xBody0_(),
    movingWalls_(),
    pairXi_(),
    subCycle_(true),
    rayleighFraction_(0.2),
    nStepsPerContact_(25),
    maxOuterDeltaT_(VGREAT),
    nSubCycles_(0),
    deltaTDem_(0),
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
    if (subCycle_)
    {
        return maxOuterDeltaT_;
    }
    return min(stableDeltaT(), maxOuterDeltaT_);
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

    deltaTDem_ = stableDeltaT();
    nSubCycles_ = max(label(1), label(std::ceil(Dt/deltaTDem_ - 1e-9)));
    const scalar dt = Dt/nSubCycles_;
    deltaTDem_ = dt;

    // The moving walls' frames at the sub-steps, once for all grains
    for (const triSurfaceWall& w : walls_)
    {
        w.prepareSubSteps(nSubCycles_);
    }

    if (size() || rebuild_)
    {
        subCycle(nSubCycles_, dt);
    }
    nParticleSteps_ += scalar(size())*nSubCycles_;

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
