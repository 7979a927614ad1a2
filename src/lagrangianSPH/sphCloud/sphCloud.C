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
#include "particleRegion.H"
#include "uniformDimensionedFields.H"
#include "IFstream.H"
#include <chrono>
#include <ctime>

#ifdef _OPENMP
    #include <omp.h>
#endif

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(sphCloud, 0);
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

double Foam::sphCloud::now()
{
    return std::chrono::duration<double>
    (
        std::chrono::steady_clock::now().time_since_epoch()
    ).count();
}


double Foam::sphCloud::cpuNow()
{
    timespec ts;
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return ts.tv_sec + 1e-9*ts.tv_nsec;
}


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

    xsphEps_ = dict.lookupOrDefault<scalar>("xsph", 0.5);
    xsphContinuity_ = dict.lookupOrDefault<Switch>("xsphContinuity", false);
    if (!(xsphEps_ >= 0 && xsphEps_ <= 1))
    {
        FatalIOErrorInFunction(dict)
            << "entry 'xsph' must be in [0, 1], got " << xsphEps_
            << exit(FatalIOError);
    }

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

    // Density range
    {
        const Pair<scalar> range
        (
            dict.lookupOrDefault<Pair<scalar>>
            (
                "densityRange",
                Pair<scalar>(0.5, 2)
            )
        );
        rhoRatioMin_ = range.first();
        rhoRatioMax_ = range.second();
        if (!(rhoRatioMin_ > 0) || !(rhoRatioMax_ > rhoRatioMin_))
        {
            FatalIOErrorInFunction(dict)
                << "entry 'densityRange' needs 0 < min < max, got " << range
                << exit(FatalIOError);
        }
    }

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

    // Gravity: constant/g, as OpenFOAM solvers read it
    const word gName("g");
    if (time_.foundObject<uniformDimensionedVectorField>(gName))
    {
        g_ = time_.lookupObject<uniformDimensionedVectorField>(gName).value();
    }
    else
    {
        IOobject gIO
        (
            gName,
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
        else
        {
            Info<< "fluid: no " << time_.constant()/gName
                << ", gravity is zero" << endl;
        }
    }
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
    const dictionary& fluidDict = dict_.subDict("initialFluid");
    initialFluidFractionPending_ =
        fluidDict.lookupOrDefault<Switch>("fluidFractionFromGrains", false);

    DynamicList<point> pts;
    DynamicList<vector> Us;
    DynamicList<scalar> rhos;

    const scalar magG = mag(g_);
    const vector gHat(magG > 0 ? g_/magG : vector::zero);

    // A lattice point nearer a wall than the lattice's own wall distance
    // dx/2 starts inside the repulsive force's range and is launched (from
    // 0.8 r0 with about sqrt(1.5 D), metres per second).  Lattices cut by
    // curved or oblique walls leave such points: they are moved out along
    // the wall normal to the clearance (push, the default: no gap, no mass
    // lost) or left out (drop)
    const scalar clearance =
        (1 - 1e-6)*fluidDict.lookupOrDefault<scalar>("wallClearance", 0.5*dx_);
    const word action
    (
        fluidDict.lookupOrDefault<word>("wallClearanceAction", "push")
    );
    if (action != "push" && action != "drop")
    {
        FatalIOErrorInFunction(fluidDict)
            << "entry 'wallClearanceAction' must be push or drop, got "
            << action << exit(FatalIOError);
    }
    const bool push = (action == "push");
    DynamicList<wallContact> contacts;

    for (const entry& e : fluidDict)
    {
        if (!e.isDict())
        {
            continue;
        }
        const dictionary& rDict = e.dict();
        autoPtr<particleRegion> region(particleRegion::New(rDict, time_));

        const pointField lattice(region->lattice(dx_));
        const vector U0(rDict.lookupOrDefault<vector>("U", Zero));
        const bool hydrostatic =
            rDict.lookupOrDefault<Switch>("hydrostatic", false);

        // Hydrostatic start: the pressure of the column above, from the
        // highest lattice point plus half a spacing (the free surface)
        scalar top = -GREAT;
        for (const point& p : lattice)
        {
            top = max(top, -(p & gHat));
        }
        top += 0.5*dx_;

        label nClose = 0;
        const label nBefore = pts.size();
        for (point p : lattice)
        {
            if (clearance > 0 && !walls_.empty())
            {
                contacts.clear();
                walls_.findContacts(p, clearance, contacts);
                if (contacts.size())
                {
                    ++nClose;
                    if (!push)
                    {
                        continue;
                    }
                    // Out of each wall in turn (corners: both), checked
                    // once more; a point that cannot be cleared is dropped
                    for (label iter = 0; iter < 3 && contacts.size(); ++iter)
                    {
                        for (const wallContact& c : contacts)
                        {
                            p += (clearance*(1 + 1e-6) - c.distance)*c.normal;
                        }
                        contacts.clear();
                        walls_.findContacts(p, clearance, contacts);
                    }
                    if (contacts.size())
                    {
                        continue;
                    }
                }
            }
            pts.append(p);
            Us.append(U0);
            if (hydrostatic && magG > 0)
            {
                const scalar depth = top + (p & gHat);
                rhos.append(eos_.rho(eos_.rho0()*magG*depth, 1));
            }
            else
            {
                rhos.append(eos_.rho0());
            }
        }

        Info<< "fluid: region " << region->name() << " (" << region->type()
            << "): " << pts.size() - nBefore << " particles";
        if (nClose)
        {
            Info<< " (" << nClose << " lattice points nearer a wall than "
                << clearance << (push ? " moved out)" : " left out)");
        }
        Info<< endl;
    }

    const label n = pts.size();
    positions_.transfer(pts);
    U_.transfer(Us);
    rho_.transfer(rhos);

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


void Foam::sphCloud::resizeWork()
{
    const label n = size();

    dUdt_.setSize(n, Zero);
    drhodt_.setSize(n, Zero);
    dxsph_.setSize(n, Zero);
    dxsphNew_.setSize(n, Zero);
    wallModel_->resize(n);
    if (diffusion_->renormalised())
    {
        // New particles: no gradient until their first force sweep
        gradRho_.setSize(n, Zero);
        // and M_a summed afresh in the next one (kept between sums only
        // when they are sparse)
        if (diffusion_->renormalisationInterval() > 1)
        {
            invMoments_.setSize(n, symmTensor::I);
        }
        sweepsSinceMoments_ = -1;
    }

    resizePairData(n);
}


void Foam::sphCloud::resizePairData(const label n)
{
    // No padding: the ranges of cellRanges lie within [0, n)
    sx_.setSize(n);
    sy_.setSize(n);
    sz_.setSize(n);
    sux_.setSize(n);
    suy_.setSize(n);
    suz_.setSize(n);
    sInvRho_.setSize(n);
    sP_.setSize(n);
    sInvEps_.setSize(n);
    if (diffusion_->delta() > 0)
    {
        sRhoI_.setSize(n);
    }
    if (diffusion_->renormalised())
    {
        sGx_.setSize(n);
        sGy_.setSize(n);
        sGz_.setSize(n);
    }
    if (xsphContinuity_)
    {
        svx_.setSize(n);
        svy_.setSize(n);
        svz_.setSize(n);
    }
}


void Foam::sphCloud::permuteAll(const label n)
{
    const labelList& order = cells_.order();
    const bool par = parallel();

    permuteList(ids_, order, n, 1, par);
    permuteList(positions_, order, n, 1, par);
    permuteList(U_, order, n, 1, par);
    permuteList(rho_, order, n, 1, par);
    permuteList(p_, order, n, 1, par);
    permuteList(mass_, order, n, 1, par);
    permuteList(eps_, order, n, 1, par);
    permuteList(fInt_, order, n, 1, par);
    if (gradEps_.size())
    {
        permuteList(gradEps_, order, n, 1, par);
    }
    permuteList(dUdt_, order, n, 1, par);
    permuteList(drhodt_, order, n, 1, par);
    permuteList(dxsph_, order, n, 1, par);
    permuteList(dxsphNew_, order, n, 1, par);
    wallModel_->permute(order, n, par);
    if (gradRho_.size())
    {
        permuteList(gradRho_, order, n, 1, par);
    }
    if (invMoments_.size())
    {
        permuteList(invMoments_, order, n, 1, par);
    }
}


void Foam::sphCloud::rebuild(const bool removeOutside)
{
    const label n0 = size();

    // New order of the particles: cell order, less those that leave
    const labelList& sorted = cells_.bin(positions_);
    labelList& order = cells_.order();

    label n = 0;
    if (removeOutside)
    {
        // Particles outside the domain or flagged in a remove zone (zone_
        // of this step's flag pass) leave, booked by slot
        const bool zones = zone_.size() == n0;
        label nOut = 0;
        for (label k = 0; k < n0; ++k)
        {
            const label i = sorted[k];
            if (hasDomain_ && !domain_.contains(positions_[i]))
            {
                ledger_->recordRemoved(zones_.outOfDomain(), 0, mass_[i]);
                // Where and how fast: an opening or a leak in the walls
                if (nOut < 10)
                {
                    Info<< "fluid: particle " << ids_[i]
                        << " left the domain at " << positions_[i]
                        << " with U " << U_[i] << " at time "
                        << time_.timeName() << endl;
                }
                ++nOut;
            }
            else if (zones && zone_[i] >= 0)
            {
                ledger_->recordRemoved(zone_[i], 0, mass_[i]);
            }
            else
            {
                order[n++] = i;
            }
        }
        if (nOut)
        {
            nRemoved_ += nOut;
            Info<< "fluid: removed " << nOut
                << " particles leaving the domain " << domain_
                << " (total " << nRemoved_ << ')' << endl;
        }
    }
    else
    {
        for (label k = 0; k < n0; ++k)
        {
            order[k] = sorted[k];
        }
        n = n0;
    }

    cells_.sortByX(positions_, n);
    permuteAll(n);

    if (n < n0)
    {
        // The work arrays follow the particle count
        dxsphNew_.setSize(n);
        resizePairData(n);
    }

    // A removal can move the cells: then bin and permute once more
    if (cells_.rebin(positions_))
    {
        permuteAll(n);
        ++timings_.nRegrids;
    }
    cells_.finish(positions_);
    ++timings_.nRebuilds;
}


Foam::label Foam::sphCloud::pairThreads() const
{
    label nT = 1;
    #ifdef _OPENMP
    if (size() >= minParallelSize_)
    {
        nT = omp_get_max_threads();
    }
    #endif
    return max(label(1), min(nT, size()));
}


void Foam::sphCloud::pack(const scalar dtPredict, const bool forces)
{
    const label n = size();
    const bool diffusion = diffusion_->delta() > 0;
    const bool renormalised = diffusion_->renormalised();
    const pressureGradient& pg = *pressureGradient_;

    #pragma omp parallel for schedule(static) if(parallel())
    for (label i = 0; i < n; ++i)
    {
        const point& x = positions_[i];
        sx_[i] = x.x();
        sy_[i] = x.y();
        sz_[i] = x.z();

        const vector u(U_[i] + dtPredict*dUdt_[i]);
        sux_[i] = u.x();
        suy_[i] = u.y();
        suz_[i] = u.z();

        const scalar r = rho_[i];
        sInvRho_[i] = 1/r;
        // 1/eps of the fluidDensity form's pair terms
        sInvEps_[i] = pg.invEps(eps_[i]);
        if (forces)
        {
            // Terms of sphPairTerms::pressure
            sP_[i] = pg.pressureTerm(eos_.p(r, eps_[i]), r, eps_[i]);
        }
        else if (diffusion)
        {
            sRhoI_[i] = r/eps_[i];
            if (renormalised)
            {
                const vector& gr = gradRho_[i];
                sGx_[i] = gr.x();
                sGy_[i] = gr.y();
                sGz_[i] = gr.z();
            }
        }
        if (!forces && xsphContinuity_)
        {
            // The drift of the first half step
            const vector& d = dxsph_[i];
            svx_[i] = u.x() + d.x();
            svy_[i] = u.y() + d.y();
            svz_[i] = u.z() + d.z();
        }
        if (forces && renormalised)
        {
            // The force sweep takes the gradient of the new densities
            sRhoI_[i] = r/eps_[i];
        }
    }
}


void Foam::sphCloud::calcDensityRates()
{
    const double t0 = now();
    const double c0 = cpuNow();

    (this->*sweeps_.density)();

    timings_.forces += now() - t0;
    timings_.cpuForces += cpuNow() - c0;
}


void Foam::sphCloud::calcForces()
{
    const double t0 = now();
    const double c0 = cpuNow();

    (this->*sweeps_.force)();

    const double t1 = now();
    timings_.cpuForces += cpuNow() - c0;
    wallModel_->addForces
    (
        positions_, sux_.data(), suy_.data(), suz_.data(), parallel(),
        timings_.wallQueries, timings_.wallSearches
    );

    timings_.forces += t1 - t0;
    timings_.walls += now() - t1;
}


void Foam::sphCloud::reinitialiseDensity()
{
    const double t0 = now();

    (this->*sweeps_.shepard)();

    const label n = size();
    #pragma omp parallel for schedule(static) if(parallel())
    for (label i = 0; i < n; ++i)
    {
        rho_[i] = drhodt_[i];
    }

    timings_.forces += now() - t0;
}


Foam::label Foam::sphCloud::findBadParticle(const scalar dtHalf) const
{
    const label n = size();
    const scalar rho0 = eos_.rho0();

    // A particle whose own state went bad is named before the neighbours
    // it contaminated through the pair sums
    label badState = labelMax;
    label badNew = labelMax;

    #pragma omp parallel for schedule(static) if(parallel()) \
        reduction(min:badState) reduction(min:badNew)
    for (label i = 0; i < n; ++i)
    {
        const scalar ratio = rho_[i]/(eps_[i]*rho0);
        if
        (
            !std::isfinite(ratio)
         || !std::isfinite(magSqr(U_[i]) + magSqr(positions_[i]))
        )
        {
            badState = min(badState, i);
        }

        if
        (
            !std::isfinite
            (
                magSqr(U_[i] + dtHalf*newAcceleration(i))
              + magSqr(dxsphNew_[i])
            )
         || ratio < rhoRatioMin_
         || ratio > rhoRatioMax_
        )
        {
            badNew = min(badNew, i);
        }
    }

    if (badState != labelMax)
    {
        return badState;
    }
    return badNew == labelMax ? -1 : badNew;
}


void Foam::sphCloud::checkStart() const
{
    // The state handed to evolve(): the coupling's eps and fInt included
    const label n = size();
    const scalar rho0 = eos_.rho0();
    label bad = labelMax;

    #pragma omp parallel for schedule(static) if(parallel()) reduction(min:bad)
    for (label i = 0; i < n; ++i)
    {
        const scalar ratio = rho_[i]/(eps_[i]*rho0);
        if
        (
            !std::isfinite
            (
                ratio + magSqr(U_[i]) + magSqr(positions_[i])
              + magSqr(fInt_[i])
            )
         || !(eps_[i] > 0 && eps_[i] <= 1)
         || ratio < rhoRatioMin_
         || ratio > rhoRatioMax_
        )
        {
            bad = min(bad, i);
        }
    }

    if (bad != labelMax)
    {
        const word lastGood(time_.timeName(time_.value() - time_.deltaTValue()));
        writeLastGoodState();

        FatalErrorInFunction
            << "fluid particle id " << ids_[bad] << " has a non-physical"
            << " state at the start of the step to time " << time_.timeName()
            << ": position " << positions_[bad] << ", U " << U_[bad]
            << ", rho/(eps rho0) " << rho_[bad]/(eps_[bad]*rho0) << ", eps "
            << eps_[bad] << ", fInt " << fInt_[bad] << nl
            << "    (allowed densityRange " << rhoRatioMin_ << ' '
            << rhoRatioMax_ << "); that state, time " << lastGood
            << ", is written to " << time_.path()/lastGood
            << exit(FatalError);
    }
}


void Foam::sphCloud::writeLastGoodState() const
{
    // The whole case at the start of the step, not only the fluid: the
    // grains advance after the fluid, so they too are still there, and a
    // restart from latestTime must find both clouds and uniform/time
    Time& runTime = const_cast<Time&>(time_);
    const scalar t = runTime.value();
    const label index = runTime.timeIndex();
    runTime.setTime(t - runTime.deltaTValue(), index - 1);
    runTime.writeNow();
    runTime.setTime(t, index);
}


void Foam::sphCloud::failStep(const label bad, const scalar dt)
{
    const scalar dtHalf = 0.5*dt;
    const scalar rhoNew = rho_[bad];
    const vector UNew(U_[bad] + dtHalf*newAcceleration(bad));
    const point xNew(positions_[bad]);

    // Undo the drifts, the density update and the first kick: the state
    // at t - deltaT
    const label n = size();
    for (label i = 0; i < n; ++i)
    {
        positions_[i] -=
            dtHalf*(U_[i] + dxsphNew_[i]) + dtHalf*(U_[i] + dxsph_[i]);
        rho_[i] -= dt*drhodt_[i];
        U_[i] -= dtHalf*dUdt_[i];
        p_[i] = eos_.p(rho_[i], eps_[i]);
    }

    const word lastGood(time_.timeName(time_.value() - dt));
    writeLastGoodState();

    FatalErrorInFunction
        << "fluid particle id " << ids_[bad] << " has a non-physical state"
        << " at time " << time_.timeName() << ": position " << xNew
        << ", U " << UNew << ", rho/(eps rho0) "
        << rhoNew/(eps_[bad]*eos_.rho0())
        << " (allowed densityRange " << rhoRatioMin_ << ' '
        << rhoRatioMax_ << ")" << nl
        << "    the state of the last good step, time " << lastGood
        << ", is written to " << time_.path()/lastGood << nl
        << "    reduce the time step (timeStep coefficients, maxDeltaT)"
        << " or check the walls and the initial fluid"
        << exit(FatalError);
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
    h_(0),
    nu_(0),
    xsphEps_(0),
    xsphContinuity_(false),
    eta2_(0),
    diffusion_(),
    sweepsSinceMoments_(-1),
    g_(Zero),
    kernel_(),
    eos_(dict_),
    wallModel_(),
    timeStep_(dict_),
    rhoRatioMin_(0.5),
    rhoRatioMax_(2),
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
        << ", xsph " << xsphEps_
        << (xsphContinuity_ ? " (continuity with the drift)" : "");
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


void Foam::sphCloud::injectFeed()
{
    if (feeds_.empty())
    {
        return;
    }

    const scalar t1 = time_.value();
    const scalar t0 = t1 - time_.deltaTValue();

    DynamicList<point> newX;
    DynamicList<vector> newU;
    forAll(feeds_, fi)
    {
        const label nf = feeds_[fi].inject(t0, t1, newX);
        for (label k = 0; k < nf; ++k)
        {
            newU.append(feeds_[fi].U());
        }
    }

    const label nNew = newX.size();
    if (!nNew)
    {
        return;
    }

    const label n0 = size();
    const label n = n0 + nNew;
    const scalar m = eos_.rho0()*pow3(dx_);

    ids_.setSize(n);
    positions_.setSize(n);
    U_.setSize(n);
    rho_.setSize(n);
    p_.setSize(n);
    mass_.setSize(n);
    eps_.setSize(n);
    fInt_.setSize(n);
    if (gradEps_.size())
    {
        gradEps_.setSize(n, Zero);
    }
    for (label k = 0; k < nNew; ++k)
    {
        const label i = n0 + k;
        ids_[i] = nextId_++;
        positions_[i] = newX[k];
        U_[i] = newU[k];
        rho_[i] = eos_.rho0();
        eps_[i] = 1;
        p_[i] = eos_.p(rho_[i], eps_[i]);
        mass_[i] = m;
        fInt_[i] = Zero;
        ledger_->recordFed(0, m);
    }

    // Rates of the new particles: free fall until their first evaluation
    resizeWork();
    for (label i = n0; i < n; ++i)
    {
        dUdt_[i] = g_;
    }

    // Bin them in this step's rebuild
    cells_.invalidate();
    searchListValid_ = false;
}


void Foam::sphCloud::evolve()
{
    // New particles take part in this step (and its rebuild)
    injectFeed();
    const scalar dt = time_.deltaTValue();
    const scalar dtHalf = 0.5*dt;
    const label n0 = size();
    wallModel_->countStep(dt);
    searchListValid_ = false;

    // Half kick and half drift
    const double t0 = now();
    if (initialFluidFractionPending_)
    {
        FatalIOErrorInFunction(dict_)
            << "initialFluid fluidFractionFromGrains needs the DEM-SPH"
            << " coupling (constant/couplingProperties) to set it"
            << exit(FatalIOError);
    }
    const double c0 = cpuNow();
    checkStart();
    const scalar wallDisp = wallModel_->displacement(dt);
    const bool driftsEps = pressureGradient_->holdsFluidDensity();
    scalar maxStep = 0;
    label nOutside = 0;
    label nCrossings = 0;

    #pragma omp parallel for schedule(static) if(parallel()) \
        reduction(max:maxStep) reduction(+:nOutside) reduction(+:nCrossings)
    for (label i = 0; i < n0; ++i)
    {
        U_[i] += dtHalf*dUdt_[i];
        const point x0(positions_[i]);
        vector d(dtHalf*(U_[i] + dxsph_[i]));
        positions_[i] += d;

        const scalar magD = mag(d);
        maxStep = max(maxStep, magD);
        if (wallModel_->drifted(i, magD + wallDisp, x0, positions_, U_))
        {
            d = Zero;
            ++nCrossings;
        }
        if (driftsEps)
        {
            driftEps(i, d);
        }
        if (hasDomain_ && !domain_.contains(positions_[i]))
        {
            ++nOutside;
        }
    }
    cells_.addDisplacement(maxStep);

    // Remove zones: flag pass (parallel); the flagged particles leave in
    // the rebuild below, booked in serial
    const label nFlagged = zones_.flag(positions_, zone_);

    // Neighbour search: rebuild when particles moved beyond the skin or
    // left the domain
    const double t1 = now();
    if (nOutside || nFlagged || cells_.needsRebuild())
    {
        rebuild(nOutside > 0 || nFlagged > 0);
    }
    pack(0, false);
    const double t2 = now();

    // Density and XSPH at the half step
    calcDensityRates();

    // Density update and second half drift
    const double t3 = now();
    const label n = size();
    maxStep = 0;

    #pragma omp parallel for schedule(static) if(parallel()) \
        reduction(max:maxStep) reduction(+:nCrossings)
    for (label i = 0; i < n; ++i)
    {
        rho_[i] += dt*drhodt_[i];
        const point x0(positions_[i]);
        vector d(dtHalf*(U_[i] + dxsphNew_[i]));
        positions_[i] += d;

        const scalar magD = mag(d);
        maxStep = max(maxStep, magD);
        if (wallModel_->drifted(i, magD, x0, positions_, U_))
        {
            d = Zero;
            ++nCrossings;
        }
        if (driftsEps)
        {
            driftEps(i, d);
        }
    }
    cells_.addDisplacement(maxStep);
    wallModel_->countCrossings(nCrossings);
    const double t4 = now();

    // Optional Shepard filter of the density, on the new positions
    if (reinitInterval_ && time_.timeIndex() % reinitInterval_ == 0)
    {
        pack(0, false);
        reinitialiseDensity();
    }

    // Forces at the new positions and density, the velocity predicted
    pack(dtHalf, true);
    const double t5 = now();
    calcForces();

    // Second half kick, after checking the state it gives
    const double t6 = now();
    const label bad = findBadParticle(dtHalf);
    if (bad >= 0)
    {
        failStep(bad, dt);
    }

    const scalar damp =
        time_.value() <= dampingEnd_ ? 1/(1 + dt/dampingTimeScale_) : 1;

    #pragma omp parallel for schedule(static) if(parallel())
    for (label i = 0; i < n; ++i)
    {
        dUdt_[i] = newAcceleration(i);
        U_[i] = damp*(U_[i] + dtHalf*dUdt_[i]);
        p_[i] = eos_.p(rho_[i], eps_[i]);
    }

    dxsph_.swap(dxsphNew_);
    const double t7 = now();

    // At write times storage is reordered on the final positions, so a
    // restart starts from the very same grid and order
    if (time_.writeTime())
    {
        rebuild(false);
        // and the next force sweep sums M_a afresh, as a restart does
        sweepsSinceMoments_ = -1;
    }
    const double t8 = now();

    timings_.cpu += cpuNow() - c0;
    timings_.integration += (t1 - t0) + (t4 - t3) + (t7 - t6);
    timings_.search += (t2 - t1) + (t5 - t4) + (t8 - t7);
    ++timings_.nSteps;
    timings_.particleSteps += n;
}


// ************************************************************************* //
