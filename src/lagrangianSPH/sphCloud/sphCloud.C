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

#include "sphCloud.H"
#include "permuteList.H"
#include "checkKeywords.H"
#include "cubicSpline.H"
#include "wendlandC2.H"
#include "initialFluid.H"
#include "cloudGravity.H"
#include "IFstream.H"

#ifdef _OPENMP
    #include <omp.h>
#endif

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(sphCloud, 0);
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::label Foam::sphCloud::memoryKB(const word& key)
{
    IFstream is("/proc/self/status");
    if (!is.good())
    {
        return 0;
    }
    string line;
    while (is.good() && is.getLine(line))
    {
        if (line.compare(0, key.size() + 1, key + ":") == 0)
        {
            return label(std::atol(line.c_str() + key.size() + 1));
        }
    }
    return 0;
}


void Foam::sphCloud::readParameters()
{
    const dictionary& dict = dict_;

    dx_ = dict.get<scalar>("dx");
    if (!(dx_ > 0))
    {
        FatalIOErrorInFunction(dict)
            << "entry 'dx' must be > 0, got " << dx_ << exit(FatalIOError);
    }

    // A resolution that would need more particles than the machine holds
    // is refused by initialFluid before the lattice is allocated
    maxParticles_ = dict.lookupOrDefault<scalar>("maxParticles", 5e7);
    if (!(maxParticles_ >= 1))
    {
        FatalIOErrorInFunction(dict)
            << "entry 'maxParticles' must be >= 1, got " << maxParticles_
            << exit(FatalIOError);
    }

    const scalar hdx = dict.get<scalar>("hdx");
    if (!(hdx > 0))
    {
        FatalIOErrorInFunction(dict)
            << "entry 'hdx' must be > 0, got " << hdx << exit(FatalIOError);
    }
    h_ = hdx*dx_;

    nu_ = dict.get<scalar>("nu");
    if (!(nu_ >= 0))
    {
        FatalIOErrorInFunction(dict)
            << "entry 'nu' must be >= 0, got " << nu_ << exit(FatalIOError);
    }

    transport_ = transportVelocity::New(dict);

    const scalar delta = dict.lookupOrDefault<scalar>("viscosityDelta", 0.1);
    if (!(delta > 0))
    {
        FatalIOErrorInFunction(dict)
            << "entry 'viscosityDelta' must be > 0, got " << delta
            << exit(FatalIOError);
    }
    eta2_ = sqr(delta*h_);

    kernel_ = sphKernel::New(dict, h_);

    pressureGradient_ = pressureGradient::New(dict);
    diffusion_ = densityDiffusion::New(dict);

    // Neighbour search
    scalar cellFactor = 1;
    scalar skin = 0;
    {
        const dictionary nsDict(dict.subOrEmptyDict("neighbourSearch"));
        checkKeywords
        (
            nsDict,
            "neighbourSearch",
            wordList({"skin", "wallSkin", "wallCacheSkin", "cellFactor"})
        );
        skin = h_*nsDict.lookupOrDefault<scalar>("skin", 0.2);
        cellFactor = nsDict.lookupOrDefault<scalar>("cellFactor", 1);
        if (!(skin >= 0))
        {
            FatalIOErrorInFunction(dict)
                << "entry 'neighbourSearch/skin' must be >= 0, got " << skin
                << exit(FatalIOError);
        }
        if (!(cellFactor > 0.1 && cellFactor <= 1))
        {
            FatalIOErrorInFunction(dict)
                << "entry 'neighbourSearch/cellFactor' must be in (0.1, 1],"
                << " got " << cellFactor << exit(FatalIOError);
        }
    }
    cells_.reset(cellFactor*(kernel_->support() + skin), skin);

    // Density re-initialisation (Colagrossi & Landrini 2003): off unless
    // asked for
    {
        const dictionary riDict
        (
            dict.subOrEmptyDict("densityReinitialisation")
        );
        checkKeywords
        (
            riDict, "densityReinitialisation", wordList({"interval"})
        );
        reinitInterval_ = riDict.lookupOrDefault<label>("interval", 0);
    }
    if (reinitInterval_ < 0)
    {
        FatalIOErrorInFunction(dict)
            << "entry 'densityReinitialisation/interval' must be >= 0, got "
            << reinitInterval_ << exit(FatalIOError);
    }

    relaxation_.reset(new summationDensityRelaxation(dict, *kernel_, dx_));

    // Settling
    if (dict.found("damping"))
    {
        const dictionary& dDict = dict.subDict("damping");
        checkKeywords(dDict, "damping", wordList({"endTime", "timeScale"}));
        dampingEnd_ = dDict.get<scalar>("endTime");
        dampingTimeScale_ = dDict.get<scalar>("timeScale");
        if (!(dampingTimeScale_ > 0))
        {
            FatalIOErrorInFunction(dDict)
                << "entry 'timeScale' must be > 0, got " << dampingTimeScale_
                << exit(FatalIOError);
        }
    }

    // Domain: given, else the walls' box grown by a tenth of its span
    if (dict.found("domain"))
    {
        const dictionary& dDict = dict.subDict("domain");
        domain_ = boundBox(dDict.get<point>("min"), dDict.get<point>("max"));
        hasDomain_ = true;
    }
    else if (walls_.size() && walls_.bounds().valid())
    {
        domain_ = walls_.bounds();
        domain_.inflate(0.1);
        hasDomain_ = true;
    }

    profiling_ = dict.lookupOrDefault<Switch>("profiling", false);

    minParallelSize_ = dict.lookupOrDefault<label>("minParallelSize", 8192);
    if (minParallelSize_ < 0)
    {
        FatalIOErrorInFunction(dict)
            << "entry 'minParallelSize' must be >= 0, got "
            << minParallelSize_ << exit(FatalIOError);
    }

    g_ = cloudGravity(time_, "fluid");
}


void Foam::sphCloud::createInitialFluid()
{
    if (!dict_.found("initialFluid"))
    {
        FatalIOErrorInFunction(dict_)
            << "no restart fields in " << time_.timeName()/name()
            << " and no entry 'initialFluid' to create the fluid from"
            << exit(FatalIOError);
    }
    initialFluid fluid
    (
        dict_.subDict("initialFluid"), time_, walls_, eos_, dx_, g_,
        maxParticles_
    );
    initialFluidFractionPending_ = fluid.fluidFractionFromGrains();

    const label n = fluid.positions().size();
    positions_.transfer(fluid.positions());
    U_.transfer(fluid.U());
    rho_.transfer(fluid.rho());

    ids_.setSize(n);
    forAll(ids_, i)
    {
        ids_[i] = i;
    }
    mass_.setSize(n, eos_.rho0()*dx_*dx_*dx_);
    eps_.setSize(n, 1);
    fInt_.setSize(n, Zero);
    p_.setSize(n);
    forAll(p_, i)
    {
        p_[i] = eos_.p(rho_[i], eps_[i]);
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::sphCloud::sphCloud(const Time& runTime, const wallList& walls)
:
    regIOobject
    (
        IOobject
        (
            "fluid",
            runTime.timeName(),
            runTime,
            IOobject::NO_READ,
            IOobject::AUTO_WRITE
        )
    ),
    time_(runTime),
    walls_(walls),
    dict_
    (
        IOobject
        (
            "sphProperties",
            runTime.constant(),
            runTime,
            IOobject::MUST_READ,
            IOobject::NO_WRITE,
            false
        )
    ),
    dx_(0),
    maxParticles_(5e7),
    h_(0),
    nu_(0),
    transport_(),
    eta2_(0),
    diffusion_(),
    sweepsSinceMoments_(-1),
    g_(Zero),
    kernel_(),
    eos_(dict_),
    wallModel_(),
    timeStep_(dict_),
    stateCheck_(dict_),
    reinitInterval_(0),
    relaxation_(),
    dampingEnd_(-GREAT),
    dampingTimeScale_(1),
    domain_(),
    hasDomain_(false),
    profiling_(false),
    pressureGradient_(),
    initialFluidFractionPending_(false),
    cells_(1, 0),
    windows_(),
    minParallelSize_(8192),
    searchList_(),
    searchListValid_(false),
    nRemoved_(0),
    timings_(),
    wallClock_(),
    cpuClock_(),
    baseMemory_(memoryKB("VmRSS")),
    vtk_(runTime, "fluid"),
    zones_(dict_, runTime),
    feeds_(),
    ledger_(),
    zone_(),
    nextId_(0)
{
    readParameters();
    wallModel_.reset
    (
        new sphWallModel(dict_, walls_, dx_, h_, sqr(eos_.maxVelocity()))
    );
    sweeps_ = selectSweeps();

    // Feeds (after readParameters: dx and gravity)
    {
        const dictionary feedDict(dict_.subOrEmptyDict("feed"));
        for (const entry& e : feedDict)
        {
            if (!e.isDict())
            {
                FatalIOErrorInFunction(feedDict)
                    << "entry '" << e.keyword() << "' of 'feed' must be a"
                    << " dictionary" << exit(FatalIOError);
            }
            feeds_.append(new latticeFeed(e.dict(), runTime, dx_, g_));
        }
    }

    const bool restart = readRestart();
    if (!restart)
    {
        createInitialFluid();
    }

    // Books: a new run (or a restart without books) starts with the
    // particles present
    ledger_.reset
    (
        new particleMassLedger
        (
            runTime, name(), wordList(1, "water"), zones_.slotNames()
        )
    );
    if (!ledger_->restarted() && !initialFluidFractionPending_)
    {
        forAll(mass_, i)
        {
            ledger_->recordInitial(0, mass_[i]);
        }
    }

    // Ids are given in order of creation: the books count them
    nextId_ = ledger_->suppliedCount(0);
    for (const label id : ids_)
    {
        nextId_ = max(nextId_, id + 1);
    }

    resizeWork();
    rebuild(false);

    if (restart)
    {
        // The wall contacts' time-step bound of the state read, as the run
        // that wrote it had it for its next step (the forces themselves are
        // restart fields)
        scalar nQueries = 0, nSearches = 0;
        wallModel_->addForces
        (
            positions_, sux_.data(), suy_.data(), suz_.data(), parallel(),
            nQueries, nSearches
        );

        Info<< "fluid: " << size() << " particles read from "
            << time_.timeName()/name() << endl;
    }
    else
    {
        updateRates();
    }

    Info<< "fluid: kernel " << kernel_->type() << ", dx " << dx_
        << ", h " << h_ << ", rho0 " << eos_.rho0() << ", c " << eos_.c()
        << ", gamma " << eos_.gamma() << ", nu " << nu_ << ", g " << g_
        << nl
        << "    wall force ";
    wallModel_->force().writeInfo(Info);
    Info<< ", density diffusion ";
    diffusion_->writeInfo(Info);
    if (relaxation_->active())
    {
        Info<< ", density relaxation (time scale "
            << relaxation_->timeScale() << " s, lattice kernel sum "
            << relaxation_->latticeKernelSum() << ")";
    }
    Info<< ", pressure gradient "
        << pressureGradient_->type()
        << ", transport velocity ";
    transport_->writeInfo(Info);
    if (hasDomain_)
    {
        Info<< ", domain " << domain_;
    }
    Info<< nl << "    " << size() << " particles, mean neighbours "
        << meanNeighbours() << ", maxDeltaT " << maxDeltaT() << endl;
}


// * * * * * * * * * * * * * * * * Destructor  * * * * * * * * * * * * * * * //

Foam::sphCloud::~sphCloud()
{
    if (profiling_)
    {
        reportTimings(Info);
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

const Foam::cellLinkedList& Foam::sphCloud::cellList() const
{
    if (!searchList_.valid())
    {
        searchList_.reset(new cellLinkedList(kernel_->support()));
        searchListValid_ = false;
    }
    if (!searchListValid_)
    {
        searchList_->build(positions_);
        searchListValid_ = true;
    }
    return *searchList_;
}


Foam::scalar Foam::sphCloud::meanNeighbours() const
{
    const label n = size();
    if (!n)
    {
        return 0;
    }

    const scalar support = kernel_->support();
    const scalar s2 = sqr(support);
    label total = 0;

    #pragma omp parallel for schedule(static) if(parallel()) reduction(+:total)
    for (label i = 0; i < n; ++i)
    {
        const point& pi = positions_[i];
        label rBegin[sortedCellList::maxRanges];
        label rEnd[sortedCellList::maxRanges];
        const label nr =
            cells_.cellRanges
            (
                pi, support + cells_.maxDisplacement(), 0, 0, rBegin, rEnd
            );
        label count = 0;
        for (label r = 0; r < nr; ++r)
        {
            for (label j = rBegin[r]; j < rEnd[r]; ++j)
            {
                if (j != i && magSqr(pi - positions_[j]) < s2)
                {
                    ++count;
                }
            }
        }
        total += count;
    }

    return scalar(total)/n;
}


Foam::scalar Foam::sphCloud::maxDeltaT() const
{
    const label n = size();
    scalar u2Max = 0;
    scalar a2Max = 0;

    #pragma omp parallel for schedule(static) if(parallel()) reduction(max:u2Max, a2Max)
    for (label i = 0; i < n; ++i)
    {
        u2Max = max(u2Max, magSqr(U_[i]));
        a2Max = max(a2Max, magSqr(dUdt_[i]));
    }

    return timeStep_.maxDeltaT
    (
        h_, eos_.c(), nu_, u2Max, a2Max, wallModel_->maxDeltaT()
    );
}


void Foam::sphCloud::updateRates()
{
    // Rates of the current state: XSPH for the first drift, acceleration
    // for the first kick (the density rate is recomputed each step)
    if (diffusion_->renormalised())
    {
        // The density gradient of this state, for the density sweep
        pack(0, true);
        calcForces();
    }
    pack(0, false);
    calcDensityRates();
    dxsph_.swap(dxsphNew_);
    pack(0, true);
    calcForces();
    forAll(dUdt_, i)
    {
        dUdt_[i] = newAcceleration(i);
    }
    searchListValid_ = false;
}


void Foam::sphCloud::setInitialFluidFraction(const scalarField& eps)
{
    if (!initialFluidFractionPending_ || eps.size() != size())
    {
        FatalErrorInFunction
            << "no initial fluid waiting for its fluid fraction, or "
            << eps.size() << " values for " << size() << " particles"
            << exit(FatalError);
    }

    // Same volume m/rhoBar, fluid density rhoBar/eps unchanged
    forAll(mass_, i)
    {
        mass_[i] *= eps[i];
        rho_[i] *= eps[i];
        eps_[i] = eps[i];
        p_[i] = eos_.p(rho_[i], eps_[i]);
        ledger_->recordInitial(0, mass_[i]);
    }
    initialFluidFractionPending_ = false;

    updateRates();
}


void Foam::sphCloud::holdFluidDensity(const UList<scalar>& epsOld)
{
    if (!pressureGradient_->holdsFluidDensity())
    {
        return;
    }
    if (epsOld.size() != size())
    {
        FatalErrorInFunction
            << epsOld.size() << " old fluid fractions for " << size()
            << " particles" << exit(FatalError);
    }

    const label n = size();
    #pragma omp parallel for schedule(static) if(parallel())
    for (label i = 0; i < n; ++i)
    {
        rho_[i] *= eps_[i]/epsOld[i];
    }
}


// ************************************************************************* //
