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
#include "threadBuffers.H"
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

    // Pressure term (see the header)
    {
        const word form
        (
            dict.lookupOrDefault<word>("pressureGradient", "fluidDensity")
        );
        if (form == "fluidDensity")
        {
            pressureFluidDensity_ = true;
        }
        else if (form == "superficialDensity")
        {
            pressureFluidDensity_ = false;
        }
        else
        {
            FatalIOErrorInFunction(dict)
                << "unknown pressureGradient " << form
                << ", valid forms: (fluidDensity superficialDensity)"
                << exit(FatalIOError);
        }
    }

    // Density diffusion: none (default), molteniColagrossi or deltaSPH
    {
        const dictionary ddDict(dict.subOrEmptyDict("densityDiffusion"));
        checkKeywords
        (
            ddDict,
            "densityDiffusion",
            wordList
            ({
                "type", "delta", "hydrostaticCorrection",
                "renormalisationInterval"
            })
        );
        const word ddType(ddDict.lookupOrDefault<word>("type", "none"));
        if (ddType == "none")
        {
            deltaSPH_ = 0;
        }
        else if (ddType == "molteniColagrossi")
        {
            deltaSPH_ = ddDict.lookupOrDefault<scalar>("delta", 0.1);
            ddHydrostatic_ =
                ddDict.lookupOrDefault<Switch>("hydrostaticCorrection", true);
            if (ddDict.found("renormalisationInterval"))
            {
                FatalIOErrorInFunction(dict)
                    << "entry 'densityDiffusion/renormalisationInterval' is"
                    << " for type deltaSPH: molteniColagrossi has no"
                    << " renormalisation" << exit(FatalIOError);
            }
            if (!(deltaSPH_ > 0))
            {
                FatalIOErrorInFunction(dict)
                    << "entry 'densityDiffusion/delta' must be > 0, got "
                    << deltaSPH_ << exit(FatalIOError);
            }
        }
        else if (ddType == "deltaSPH")
        {
            deltaSPH_ = ddDict.lookupOrDefault<scalar>("delta", 0.1);
            ddRenormalised_ = true;
            // The renormalised gradient removes every linear density
            // field, the hydrostatic one included
            ddHydrostatic_ = false;
            if (ddDict.found("hydrostaticCorrection"))
            {
                FatalIOErrorInFunction(dict)
                    << "entry 'densityDiffusion/hydrostaticCorrection' is"
                    << " for type molteniColagrossi: deltaSPH subtracts the"
                    << " local density gradient, the hydrostatic one included"
                    << exit(FatalIOError);
            }
            if (!(deltaSPH_ > 0))
            {
                FatalIOErrorInFunction(dict)
                    << "entry 'densityDiffusion/delta' must be > 0, got "
                    << deltaSPH_ << exit(FatalIOError);
            }
            renormalisationInterval_ =
                ddDict.lookupOrDefault<label>("renormalisationInterval", 1);
            if (renormalisationInterval_ < 1)
            {
                FatalIOErrorInFunction(dict)
                    << "entry 'densityDiffusion/renormalisationInterval'"
                    << " must be at least 1 (force sweeps), got "
                    << renormalisationInterval_ << exit(FatalIOError);
            }
        }
        else
        {
            FatalIOErrorInFunction(dict)
                << "unknown densityDiffusion type " << ddType
                << ", valid types: (none molteniColagrossi deltaSPH)"
                << exit(FatalIOError);
        }
    }

    // Time-step criteria
    {
        const dictionary tsDict(dict.subOrEmptyDict("timeStep"));
        checkKeywords
        (
            tsDict, "timeStep", wordList({"CFL", "viscous", "force", "wall"})
        );
        cflCoeff_ = tsDict.lookupOrDefault<scalar>("CFL", 0.2);
        viscousCoeff_ = tsDict.lookupOrDefault<scalar>("viscous", 0.125);
        forceCoeff_ = tsDict.lookupOrDefault<scalar>("force", 0.25);
        wallCoeff_ = tsDict.lookupOrDefault<scalar>("wall", 0.5);
        if
        (
            !(cflCoeff_ > 0) || !(viscousCoeff_ > 0) || !(forceCoeff_ > 0)
         || !(wallCoeff_ > 0)
        )
        {
            FatalIOErrorInFunction(dict)
                << "entries 'timeStep/CFL', 'viscous', 'force' and 'wall'"
                << " must be > 0, got " << cflCoeff_ << ", " << viscousCoeff_
                << ", " << forceCoeff_ << ", " << wallCoeff_
                << exit(FatalIOError);
        }
    }

    // Neighbour search
    scalar cellFactor = 1;
    {
        const dictionary nsDict(dict.subOrEmptyDict("neighbourSearch"));
        checkKeywords
        (
            nsDict,
            "neighbourSearch",
            wordList({"skin", "wallSkin", "wallCacheSkin", "cellFactor"})
        );
        skin_ = h_*nsDict.lookupOrDefault<scalar>("skin", 0.2);
        wallSkin_ = h_*nsDict.lookupOrDefault<scalar>("wallSkin", 2);
        wallCacheSkin_ =
            h_*nsDict.lookupOrDefault<scalar>("wallCacheSkin", 0.5);
        cellFactor = nsDict.lookupOrDefault<scalar>("cellFactor", 1);
        if (!(skin_ >= 0) || !(wallSkin_ >= 0) || !(wallCacheSkin_ >= 0))
        {
            FatalIOErrorInFunction(dict)
                << "entries 'neighbourSearch/skin', 'wallSkin' and"
                << " 'wallCacheSkin' must be >= 0" << exit(FatalIOError);
        }
        if (!(cellFactor > 0.1 && cellFactor <= 1))
        {
            FatalIOErrorInFunction(dict)
                << "entry 'neighbourSearch/cellFactor' must be in (0.1, 1],"
                << " got " << cellFactor << exit(FatalIOError);
        }
    }
    grid_.setCellSize(cellFactor*(kernel_->support() + skin_));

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

    // Relaxation towards the summation density: off unless asked for
    if (dict.found("densityRelaxation"))
    {
        const dictionary& rDict = dict.subDict("densityRelaxation");
        checkKeywords
        (
            rDict,
            "densityRelaxation",
            wordList({"timeScale", "maxCentroidOffset", "minFluidFraction"})
        );
        if (!rDict.found("timeScale"))
        {
            FatalIOErrorInFunction(dict)
                << "entry 'densityRelaxation/timeScale' is missing (s, well"
                << " above the acoustic period L/c of the fluid)"
                << exit(FatalIOError);
        }
        relaxTimeScale_ = rDict.get<scalar>("timeScale");
        relaxMaxOffset_ =
            rDict.lookupOrDefault<scalar>("maxCentroidOffset", 0.1);
        relaxMinFluidFraction_ =
            rDict.lookupOrDefault<scalar>("minFluidFraction", 0.95);
        if (!(relaxTimeScale_ > 0))
        {
            FatalIOErrorInFunction(dict)
                << "entry 'densityRelaxation/timeScale' must be > 0, got "
                << relaxTimeScale_ << exit(FatalIOError);
        }
        if (!(relaxMaxOffset_ > 0 && relaxMaxOffset_ <= 1))
        {
            FatalIOErrorInFunction(dict)
                << "entry 'densityRelaxation/maxCentroidOffset' must be in"
                << " (0, 1], got " << relaxMaxOffset_ << exit(FatalIOError);
        }
        if (!(relaxMinFluidFraction_ >= 0 && relaxMinFluidFraction_ < 1))
        {
            FatalIOErrorInFunction(dict)
                << "entry 'densityRelaxation/minFluidFraction' must be in"
                << " [0, 1), got " << relaxMinFluidFraction_
                << exit(FatalIOError);
        }

        // The kernel summed over the initial lattice
        const scalar support = kernel_->support();
        const label nc = label(support/dx_) + 1;
        scalar sum = 0;
        for (label a = -nc; a <= nc; ++a)
        {
            for (label b = -nc; b <= nc; ++b)
            {
                for (label c = -nc; c <= nc; ++c)
                {
                    const scalar r = dx_*Foam::sqrt(scalar(a*a + b*b + c*c));
                    if (r < support)
                    {
                        sum += kernel_->W(r);
                    }
                }
            }
        }
        latticeKernelSum_ = sum*pow3(dx_);
    }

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
    wallClear_.setSize(n);
    wallClear_ = 0;
    // New particles: no cached wall triangles (the cache is only ever a
    // superset, so dropping it changes nothing but the time)
    const label nW = walls_.size();
    wallCacheState_.setSize(wallCacheSkin_ > 0 ? n : 0);
    wallCacheState_ = 0;
    wallCacheEnd_.setSize(wallCacheState_.size()*nW);
    wallCacheFaces_.setSize(wallCacheState_.size()*wallCacheCapacity);
    wallCacheRef_.setSize(wallCacheState_.size()*nW);
    if (ddRenormalised_)
    {
        // New particles: no gradient until their first force sweep
        gradRho_.setSize(n, Zero);
        // and M_a summed afresh in the next one (kept between sums only
        // when they are sparse)
        if (renormalisationInterval_ > 1)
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
    if (deltaSPH_ > 0)
    {
        sRhoI_.setSize(n);
    }
    if (ddRenormalised_)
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


void Foam::sphCloud::sortCellsByX(const label n)
{
    const labelList& pointCell = grid_.pointCell();

    label k0 = 0;
    while (k0 < n)
    {
        const label c = pointCell[order_[k0]];
        label k1 = k0 + 1;
        while (k1 < n && pointCell[order_[k1]] == c)
        {
            ++k1;
        }
        std::sort
        (
            order_.begin() + k0,
            order_.begin() + k1,
            [this](const label a, const label b)
            {
                const scalar xa = positions_[a].x();
                const scalar xb = positions_[b].x();
                return xa < xb || (xa == xb && a < b);
            }
        );
        k0 = k1;
    }
}


void Foam::sphCloud::permuteAll(const label n)
{
    permute(ids_, n);
    permute(positions_, n);
    permute(U_, n);
    permute(rho_, n);
    permute(p_, n);
    permute(mass_, n);
    permute(eps_, n);
    permute(fInt_, n);
    if (gradEps_.size())
    {
        permute(gradEps_, n);
    }
    permute(dUdt_, n);
    permute(drhodt_, n);
    permute(dxsph_, n);
    permute(dxsphNew_, n);
    permute(wallClear_, n);
    if (wallCacheState_.size())
    {
        const label nW = walls_.size();
        permute(wallCacheState_, n);
        permute(wallCacheEnd_, n, nW);
        permute(wallCacheFaces_, n, wallCacheCapacity);
        permute(wallCacheRef_, n, nW);
    }
    if (gradRho_.size())
    {
        permute(gradRho_, n);
    }
    if (invMoments_.size())
    {
        permute(invMoments_, n);
    }
}


void Foam::sphCloud::rebuild(const bool removeOutside)
{
    const label n0 = size();

    // New order of the particles (rebuilds are rare next to steps)
    order_.setSize(n0);

    grid_.build(positions_);
    const labelList& sorted = grid_.sortedIndices();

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
                order_[n++] = i;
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
            order_[k] = sorted[k];
        }
        n = n0;
    }

    sortCellsByX(n);
    permuteAll(n);

    if (n < n0)
    {
        // The work arrays follow the particle count
        dxsphNew_.setSize(n);
        resizePairData(n);
    }

    // Storage is now in cell order: the grid of the reordered points has
    // sortedIndices() = identity, every row of cells is an index range.
    // A removal can move the lower corner of the points, and with it the
    // cells (or grow them, see cellLinkedList::build): then bin once more
    // (the same points give the same grid)
    grid_.build(positions_);
    {
        const labelList& sorted2 = grid_.sortedIndices();
        bool identity = true;
        for (label k = 0; k < n && identity; ++k)
        {
            identity = sorted2[k] == k;
        }
        if (!identity)
        {
            for (label k = 0; k < n; ++k)
            {
                order_[k] = sorted2[k];
            }
            sortCellsByX(n);
            permuteAll(n);
            grid_.build(positions_);
            ++timings_.nRegrids;
        }
    }
    binnedX_.setSize(n);
    for (label k = 0; k < n; ++k)
    {
        binnedX_[k] = positions_[k].x();
    }

    if (n)
    {
        gridOrigin_ = positions_[0];
        for (const point& p : positions_)
        {
            gridOrigin_ = min(gridOrigin_, p);
        }

        // The stencil of the pair loops relies on the grid's layout
        // (origin at the lower corner of the points, x fastest)
        const scalar gs = grid_.gridSize();
        const labelVector& nc = grid_.nCells();
        const point probe(gridOrigin_ + 0.5*gs*vector(1, 1, 1));
        const label expect =
            (nc.x() > 1 ? 1 : 0)
          + (nc.y() > 1 ? nc.x() : 0)
          + (nc.z() > 1 ? nc.x()*nc.y() : 0);
        const point probe2
        (
            probe
          + gs*vector(nc.x() > 1, nc.y() > 1, nc.z() > 1)
        );
        if (grid_.cellIndex(probe) != 0 || grid_.cellIndex(probe2) != expect)
        {
            FatalErrorInFunction
                << "unexpected cellLinkedList layout: the fluid's stencil"
                << " needs the grid origin at the lower corner of the points"
                << abort(FatalError);
        }
    }

    order_.clear();
    maxDisp_ = 0;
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


Foam::label Foam::sphCloud::setupPairWindows
(
    const scalar R,
    const label nComp
)
{
    const label n = size();
    const label nT = pairThreads();

    pairBegin_.setSize(nT + 1);
    pairWindowEnd_.setSize(nT);
    if (pairAcc_.size() < nT*maxPairComponents)
    {
        pairAcc_.setSize(nT*maxPairComponents);
    }
    for (label t = 0; t <= nT; ++t)
    {
        pairBegin_[t] = label((int64_t(n)*t)/nT);
    }

    // The pairs of thread t reach at most the cell of its last particle
    // plus m cells in each direction (storage is in cell order, x fastest;
    // binned positions are within maxDisp_ of the current ones)
    const labelVector& nc = grid_.nCells();
    const label nxy = nc.x()*nc.y();
    const label nCells = nxy*nc.z();
    const label m = label((R + maxDisp_)/grid_.gridSize()) + 1;
    const labelList& pointCell = grid_.pointCell();
    const labelList& cellStart = grid_.cellStart();
    const bool binned = grid_.nPoints() == n && pointCell.size() >= n;

    for (label t = 0; t < nT; ++t)
    {
        const label e = pairBegin_[t + 1];
        label end = n;
        if (binned && e > pairBegin_[t])
        {
            const label last = pointCell[e - 1] + m*(1 + nc.x() + nxy) + 1;
            end = max(e, cellStart[min(last, nCells)]);
        }
        pairWindowEnd_[t] = end;

        const label len = end - pairBegin_[t];
        for (label c = 0; c < nComp; ++c)
        {
            scalarField& w = pairAcc_[t*maxPairComponents + c];
            if (w.size() < len)
            {
                w.setSize(len);
            }
        }
    }

    #pragma omp parallel num_threads(nT) if(nT > 1)
    for (label t = threadIndex(); t < nT; t += threadCount())
    {
        const label len = pairWindowEnd_[t] - pairBegin_[t];
        for (label c = 0; c < nComp; ++c)
        {
            scalar* __restrict__ w = pairWindow(t, c);
            for (label k = 0; k < len; ++k)
            {
                w[k] = 0;
            }
        }
    }

    return nT;
}


void Foam::sphCloud::pack(const scalar dtPredict, const bool forces)
{
    const label n = size();
    const bool diffusion = deltaSPH_ > 0;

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
        sInvEps_[i] = pressureFluidDensity_ ? 1/eps_[i] : 1;
        if (forces)
        {
            // Terms of sphPairTerms::pressure
            if (pressureFluidDensity_)
            {
                const scalar e = eps_[i];
                sP_[i] = eos_.p(r, e)*e/(r*r);
            }
            else
            {
                sP_[i] = eos_.p(r, eps_[i])/(r*r);
            }
        }
        else if (diffusion)
        {
            sRhoI_[i] = r/eps_[i];
            if (ddRenormalised_)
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
        if (forces && ddRenormalised_)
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
    const bool diffusion = deltaSPH_ > 0;

    const bool grad = ddRenormalised_;

    if (isA<sphKernels::cubicSpline>(*kernel_))
    {
        const auto& k = refCast<const sphKernels::cubicSpline>(*kernel_);
        grad ? densitySweepOf<sphKernels::cubicSpline, true, true>(k)
      : diffusion ? densitySweepOf<sphKernels::cubicSpline, true, false>(k)
      : densitySweepOf<sphKernels::cubicSpline, false, false>(k);
    }
    else if (isA<sphKernels::wendlandC2>(*kernel_))
    {
        const auto& k = refCast<const sphKernels::wendlandC2>(*kernel_);
        grad ? densitySweepOf<sphKernels::wendlandC2, true, true>(k)
      : diffusion ? densitySweepOf<sphKernels::wendlandC2, true, false>(k)
      : densitySweepOf<sphKernels::wendlandC2, false, false>(k);
    }
    else
    {
        // Any other kernel: through its virtual functions
        grad ? densitySweepOf<sphKernel, true, true>(*kernel_)
      : diffusion ? densitySweepOf<sphKernel, true, false>(*kernel_)
      : densitySweepOf<sphKernel, false, false>(*kernel_);
    }

    timings_.forces += now() - t0;
    timings_.cpuForces += cpuNow() - c0;
}


void Foam::sphCloud::calcForces()
{
    const double t0 = now();
    const double c0 = cpuNow();

    if (isA<sphKernels::cubicSpline>(*kernel_))
    {
        forceSweepOf(refCast<const sphKernels::cubicSpline>(*kernel_));
    }
    else if (isA<sphKernels::wendlandC2>(*kernel_))
    {
        forceSweepOf(refCast<const sphKernels::wendlandC2>(*kernel_));
    }
    else
    {
        forceSweepOf(*kernel_);
    }

    const double t1 = now();
    timings_.cpuForces += cpuNow() - c0;
    addWallForces();

    timings_.forces += t1 - t0;
    timings_.walls += now() - t1;
}


void Foam::sphCloud::reinitialiseDensity()
{
    const double t0 = now();

    if (isA<sphKernels::cubicSpline>(*kernel_))
    {
        shepardSweep(refCast<const sphKernels::cubicSpline>(*kernel_));
    }
    else if (isA<sphKernels::wendlandC2>(*kernel_))
    {
        shepardSweep(refCast<const sphKernels::wendlandC2>(*kernel_));
    }
    else
    {
        shepardSweep(*kernel_);
    }

    const label n = size();
    #pragma omp parallel for schedule(static) if(parallel())
    for (label i = 0; i < n; ++i)
    {
        rho_[i] = drhodt_[i];
    }

    timings_.forces += now() - t0;
}


Foam::scalar Foam::sphCloud::wallDisplacement() const
{
    // Rigid motion: |U(x)| = |omega ^ x + U0| is convex in x, so its
    // largest value over a wall is at a corner of the wall's box
    scalar umax = 0;
    for (const triSurfaceWall& w : walls_)
    {
        if (w.active() && w.moving())
        {
            const boundBox& bb = w.bounds();
            const pointField corners(bb.points());
            for (const point& corner : corners)
            {
                umax = max(umax, mag(w.velocity(corner)));
            }
        }
    }
    return 1.01*umax*time_.deltaTValue();
}


void Foam::sphCloud::addWallForces()
{
    if (walls_.empty())
    {
        return;
    }

    const label n = size();
    const scalar r0 = wallForce_->range();
    const scalar queryR = r0 + wallSkin_;

    threadBuffers(contactBuffers_);

    // Largest contact stiffness (sum over a particle's contacts, as the
    // forces add): the wall's time-step bound, see wallDeltaT
    scalar kMax = 0;
    label nQueries = 0;
    label nSearches = 0;

    #pragma omp parallel if(parallel()) \
        reduction(+:nQueries) reduction(+:nSearches)
    {
        label thread = 0;
        #ifdef _OPENMP
        thread = omp_get_thread_num();
        #endif
        DynamicList<wallContact>& contacts = contactBuffers_[thread];

        #pragma omp for schedule(dynamic, 512) reduction(max:kMax)
        for (label i = 0; i < n; ++i)
        {
            // Nothing within r0 can have come closer than the cleared
            // distance minus what both have moved since (wallClear_)
            if (wallClear_[i] > r0)
            {
                continue;
            }

            contacts.clear();
            ++nQueries;
            findWallContacts(i, queryR, contacts, nSearches);

            scalar dMin = queryR;
            for (const wallContact& c : contacts)
            {
                dMin = min(dMin, c.distance);
            }
            wallClear_[i] = dMin;
            const vector f(wallForce_->force(contacts));
            if (dMin < r0)
            {
                scalar k = 0;
                for (const wallContact& c : contacts)
                {
                    k += wallForce_->stiffness(c.distance);
                }
                kMax = max(kMax, k);
            }
            sux_[i] += f.x();
            suy_[i] += f.y();
            suz_[i] += f.z();
        }
    }

    wallStiffness_ = kMax;
    timings_.wallQueries += nQueries;
    timings_.wallSearches += nSearches;
}


void Foam::sphCloud::findWallContacts
(
    const label i,
    const scalar radius,
    DynamicList<wallContact>& contacts,
    label& nSearches
)
{
    const point& x = positions_[i];
    const label nW = walls_.size();

    // Per-thread work space of the octree searches
    static thread_local DynamicList<label> faces;

    if (wallCacheState_.size())
    {
        label& state = wallCacheState_[i];
        label* end = wallCacheEnd_.begin() + i*nW;
        point* ref = wallCacheRef_.begin() + i*nW;
        label* cached = wallCacheFaces_.begin() + i*wallCacheCapacity;
        const scalar skinSqr = sqr(wallCacheSkin_);

        // Any triangle now within radius of the particle was within
        // radius + skin of where it was cached, relative to each wall
        bool valid = (state != 0);
        for (label k = 0; valid && k < nW; ++k)
        {
            valid = magSqr(walls_[k].bodyPoint(x) - ref[k]) <= skinSqr;
        }

        if (!valid)
        {
            ++nSearches;
            state = 1;
            label m = 0;
            for (label k = 0; k < nW; ++k)
            {
                ref[k] = walls_[k].bodyPoint(x);
                faces.clear();
                walls_[k].candidateFaces
                (
                    ref[k], radius + wallCacheSkin_, faces
                );
                if (m + faces.size() > wallCacheCapacity)
                {
                    // Too many (a corner of fine triangles): search
                    // directly until the particle has moved on
                    state = 2;
                }
                else if (state == 1)
                {
                    std::sort(faces.begin(), faces.end());
                    std::copy(faces.begin(), faces.end(), cached + m);
                    m += faces.size();
                }
                end[k] = m;
            }
        }

        if (state == 1)
        {
            label b = 0;
            for (label k = 0; k < nW; ++k)
            {
                if (end[k] > b)
                {
                    walls_[k].findContacts
                    (
                        x, radius, k,
                        SubList<label>
                        (
                            wallCacheFaces_,
                            end[k] - b,
                            i*wallCacheCapacity + b
                        ),
                        contacts
                    );
                }
                b = end[k];
            }
            return;
        }
    }

    // Search the octrees; the same triangle order as from the cache
    ++nSearches;
    for (label k = 0; k < nW; ++k)
    {
        faces.clear();
        walls_[k].candidateFaces(walls_[k].bodyPoint(x), radius, faces);
        std::sort(faces.begin(), faces.end());
        walls_[k].findContacts(x, radius, k, faces, contacts);
    }
}


bool Foam::sphCloud::keepOffWall(const label i, const point& x0)
{
    wallContact c;
    if (!walls_.findCrossing(x0, positions_[i], c))
    {
        return false;
    }

    positions_[i] = x0;
    const scalar un = (U_[i] - c.velocity) & c.normal;
    if (un < 0)
    {
        U_[i] -= 2*un*c.normal;
    }
    // Query the walls at the next force evaluation
    wallClear_[i] = 0;
    return true;
}


Foam::scalar Foam::sphCloud::wallDeltaT() const
{
    return
        wallStiffness_ > 0
      ? wallCoeff_/std::sqrt(wallStiffness_)
      : GREAT;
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
    deltaSPH_(0),
    ddHydrostatic_(true),
    ddRenormalised_(false),
    renormalisationInterval_(1),
    sweepsSinceMoments_(-1),
    g_(Zero),
    kernel_(),
    eos_(dict_),
    wallForce_(),
    cflCoeff_(0.2),
    viscousCoeff_(0.125),
    forceCoeff_(0.25),
    wallCoeff_(0.5),
    wallStiffness_(0),
    nWallLimited_(0),
    nWallCrossings_(0),
    rhoRatioMin_(0.5),
    rhoRatioMax_(2),
    reinitInterval_(0),
    relaxTimeScale_(0),
    relaxMaxOffset_(0.1),
    relaxMinFluidFraction_(0.95),
    latticeKernelSum_(1),
    dampingEnd_(-GREAT),
    dampingTimeScale_(1),
    domain_(),
    hasDomain_(false),
    profiling_(false),
    pressureFluidDensity_(true),
    initialFluidFractionPending_(false),
    pairBegin_(),
    pairWindowEnd_(),
    pairAcc_(),
    minParallelSize_(8192),
    grid_(1),
    gridOrigin_(Zero),
    maxDisp_(0),
    skin_(0),
    wallSkin_(0),
    wallCacheSkin_(0),
    searchList_(),
    searchListValid_(false),
    nRemoved_(0),
    timings_(),
    baseMemory_(memoryKB("VmRSS")),
    vtk_(runTime, "fluid"),
    contactBuffers_(),
    zones_(dict_, runTime),
    feeds_(),
    ledger_(),
    zone_(),
    nextId_(0)
{
    readParameters();
    wallForce_ = sphWallForce::New
    (
        dict_.subOrEmptyDict("wallForce"), dx_, h_, sqr(eos_.maxVelocity())
    );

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
    wallForce_->writeInfo(Info);
    Info<< ", density diffusion "
        << (
               ddRenormalised_ ? "deltaSPH"
             : deltaSPH_ > 0 ? "molteniColagrossi"
             : "none"
           );
    if (ddRenormalised_ && renormalisationInterval_ > 1)
    {
        Info<< " (moments every " << renormalisationInterval_
            << " force sweeps)";
    }
    if (relaxTimeScale_ > 0)
    {
        Info<< ", density relaxation (time scale " << relaxTimeScale_
            << " s, lattice kernel sum " << latticeKernelSum_ << ")";
    }
    Info<< ", pressure gradient "
        << (pressureFluidDensity_ ? "fluidDensity" : "superficialDensity")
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
        label rBegin[maxCellRanges], rEnd[maxCellRanges];
        const label nr =
            cellRanges(pi, support + maxDisp_, 0, 0, rBegin, rEnd);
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

    scalar dt = cflCoeff_*h_/(eos_.c() + std::sqrt(u2Max));
    if (a2Max > 0)
    {
        dt = min(dt, forceCoeff_*std::sqrt(h_/std::sqrt(a2Max)));
    }
    if (nu_ > 0)
    {
        dt = min(dt, viscousCoeff_*h_*h_/nu_);
    }
    if (wallStiffness_ > 0)
    {
        dt = min(dt, wallDeltaT());
    }
    return dt;
}


void Foam::sphCloud::updateRates()
{
    // Rates of the current state: XSPH for the first drift, acceleration
    // for the first kick (the density rate is recomputed each step)
    if (ddRenormalised_)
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
    if (!pressureFluidDensity_)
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
    maxDisp_ = GREAT;
    searchListValid_ = false;
}


void Foam::sphCloud::evolve()
{
    // New particles take part in this step (and its rebuild)
    injectFeed();
    const scalar dt = time_.deltaTValue();
    const scalar dtHalf = 0.5*dt;
    const label n0 = size();
    if (wallStiffness_ > 0 && dt >= (1 - 1e-9)*wallDeltaT())
    {
        ++nWallLimited_;
    }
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
    const scalar wallDisp = wallDisplacement();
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
        wallClear_[i] -= magD + wallDisp;

        // Only a particle that may have reached a wall can have crossed it
        if (wallClear_[i] <= 0 && keepOffWall(i, x0))
        {
            d = Zero;
            ++nCrossings;
        }
        if (pressureFluidDensity_)
        {
            driftEps(i, d);
        }
        if (hasDomain_ && !domain_.contains(positions_[i]))
        {
            ++nOutside;
        }
    }
    maxDisp_ += maxStep;

    // Remove zones: flag pass (parallel); the flagged particles leave in
    // the rebuild below, booked in serial
    const label nFlagged = zones_.flag(positions_, zone_);

    // Neighbour search: rebuild when particles moved beyond the skin or
    // left the domain
    const double t1 = now();
    if (nOutside || nFlagged || maxDisp_ > skin_)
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
        wallClear_[i] -= magD;

        if (wallClear_[i] <= 0 && keepOffWall(i, x0))
        {
            d = Zero;
            ++nCrossings;
        }
        if (pressureFluidDensity_)
        {
            driftEps(i, d);
        }
    }
    maxDisp_ += maxStep;
    nWallCrossings_ += nCrossings;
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
