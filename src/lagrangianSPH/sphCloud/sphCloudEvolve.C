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


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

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
    if (transport_->continuityWithDrift())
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
    const bool drift = transport_->continuityWithDrift();

    // 1/eps and the pressure terms of the form's pair terms
    pressureGradient_->pairFactors
    (
        eos_, rho_, eps_, forces, sInvEps_.data(), sP_.data(), parallel()
    );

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
        if (!forces && diffusion)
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
        if (!forces && drift)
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


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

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
