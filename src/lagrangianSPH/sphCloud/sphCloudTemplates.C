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


Description
    The pair sweeps of sphCloud, templates over the kernel's type and the
    density diffusion's pairTerm (instantiated by sphCloudSweeps.C).

    The continuity/XSPH and force sweeps are symmetric: each pair is
    evaluated once, from the particle with the lower index, and both sides
    are updated (the per-pair terms are in sphPairTerms.H).  Particle i
    visits the index ranges of its stencil (sortedCellList::partnerRanges)
    from the row of its own cell on, clipped to the indices after i:
    storage is in cell order, so every range is unit-stride and its loop
    is an OpenMP simd loop, branch-free (pairs beyond the support
    contribute exact zeros), with a reduction for the i side and
    unit-stride read-modify-writes for the partners.  Each thread adds
    into its own window of accumulators (pairWindows), summed in thread
    order.

    The loops are written in the sweep itself, not in a lambda called per
    range: through a lambda's references gcc must assume that the stores
    to the accumulators change the operands, and it leaves the loops
    scalar without AVX-512's masked loads.  -fno-trapping-math
    (Make/options) lets it if-convert the kernels' selects.

\*---------------------------------------------------------------------------*/

#include "sphCloud.H"
#include "sphPairTerms.H"
#include "sphKernelQuotient.H"
#include "deltaSPH.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

template<class Kernel, class Diffusion>
void Foam::sphCloud::densitySweepOf()
{
    const Kernel& kernel = refCast<const Kernel>(*kernel_);
    relaxation_->active()
  ? densitySweep<Kernel, Diffusion, true>(kernel)
  : densitySweep<Kernel, Diffusion, false>(kernel);
}


template<class Kernel, class Diffusion, bool Relaxation>
void Foam::sphCloud::densitySweep(const Kernel& kernel)
{
    using namespace sphPairTerms;
    constexpr bool DensityDiffusion = Diffusion::active;
    constexpr bool RenormalisedGradient = Diffusion::renormalised;

    const label n = size();
    const scalar R = kernel.support() + cells_.maxDisplacement();

    const bool continuityWithDrift = transport_->continuityWithDrift();
    const scalar eta2 = eta2_;

    // A linear density field taken out of the diffused difference (the
    // hydrostatic one rho0 g.r_ab/c^2 of Fourtakas et al. 2019)
    const vector hydro(diffusion_->linearField(eos_.rho0(), g_, eos_.c()));
    const scalar hx = hydro.x();
    const scalar hy = hydro.y();
    const scalar hz = hydro.z();

    const scalar* __restrict__ x = sx_.cdata();
    const scalar* __restrict__ y = sy_.cdata();
    const scalar* __restrict__ z = sz_.cdata();
    const scalar* __restrict__ ux = sux_.cdata();
    const scalar* __restrict__ uy = suy_.cdata();
    const scalar* __restrict__ uz = suz_.cdata();
    // Velocities of the continuity term: u, or the drift u + xsph
    const scalar* __restrict__ cvx = continuityWithDrift ? svx_.cdata() : ux;
    const scalar* __restrict__ cvy = continuityWithDrift ? svy_.cdata() : uy;
    const scalar* __restrict__ cvz = continuityWithDrift ? svz_.cdata() : uz;
    const scalar* __restrict__ rho = rho_.cdata();
    const scalar* __restrict__ invRho = sInvRho_.cdata();
    const scalar* __restrict__ m = mass_.cdata();
    const scalar* __restrict__ invEps = sInvEps_.cdata();
    const scalar* __restrict__ rhoI = DensityDiffusion ? sRhoI_.cdata() : rho;

    // delta-SPH: the renormalised gradients of the last force sweep
    const scalar* __restrict__ gx = RenormalisedGradient ? sGx_.cdata() : x;
    const scalar* __restrict__ gy = RenormalisedGradient ? sGy_.cdata() : y;
    const scalar* __restrict__ gz = RenormalisedGradient ? sGz_.cdata() : z;

    // Accumulators: continuity, XSPH x y z, XSPH weight (, diffusion)
    // (, relaxation: sum_b m_b W_ab, sum_b m_b (r_b - r_a) W_ab)
    const label cRelax = DensityDiffusion ? 6 : 5;
    const label nComp = Relaxation ? cRelax + 4 : cRelax;
    const label nT = windows_.setup(n, pairThreads(), cells_, R, nComp);

    #pragma omp parallel num_threads(nT) if(nT > 1)
    for
    (
        label t = pairWindows::threadIndex();
        t < nT;
        t += pairWindows::threadCount()
    )
    {
        const label off = windows_.begin(t);
        label rBegin[sortedCellList::maxRanges];
        label rEnd[sortedCellList::maxRanges];
        scalar* __restrict__ aR = windows_.window(t, 0);
        scalar* __restrict__ aVx = windows_.window(t, 1);
        scalar* __restrict__ aVy = windows_.window(t, 2);
        scalar* __restrict__ aVz = windows_.window(t, 3);
        scalar* __restrict__ aS = windows_.window(t, 4);
        scalar* __restrict__ aD = DensityDiffusion ? windows_.window(t, 5) : aR;
        scalar* __restrict__ aW = Relaxation ? windows_.window(t, cRelax) : aR;
        scalar* __restrict__ aCx = Relaxation ? windows_.window(t, cRelax + 1) : aR;
        scalar* __restrict__ aCy = Relaxation ? windows_.window(t, cRelax + 2) : aR;
        scalar* __restrict__ aCz = Relaxation ? windows_.window(t, cRelax + 3) : aR;

        for (label i = off; i < windows_.begin(t + 1); ++i)
        {
            const scalar xi = x[i];
            const scalar yi = y[i];
            const scalar zi = z[i];
            const scalar uxi = ux[i];
            const scalar uyi = uy[i];
            const scalar uzi = uz[i];
            const scalar cvxi = cvx[i];
            const scalar cvyi = cvy[i];
            const scalar cvzi = cvz[i];
            const scalar rhoi = rho[i];
            const scalar rhoIi = rhoI[i];
            const scalar mi = m[i];
            const scalar invEpsi = invEps[i];
            const scalar vi = DensityDiffusion ? mi*invRho[i] : 0;
            const scalar gxi = RenormalisedGradient ? gx[i] : 0;
            const scalar gyi = RenormalisedGradient ? gy[i] : 0;
            const scalar gzi = RenormalisedGradient ? gz[i] : 0;

            scalar sumR = 0, sumD = 0, sumS = 0, vx = 0, vy = 0, vz = 0;
            scalar sumW = 0, cx = 0, cy = 0, cz = 0;

            // Each pair once: the partners after i in storage order
            const label nr =
                cells_.partnerRanges
                (
                    i, point(xi, yi, zi), R, rBegin, rEnd
                );
            for (label r = 0; r < nr; ++r)
            {
                const label b = rBegin[r];
                const label e = rEnd[r];

                scalar lR = 0, lD = 0, lS = 0, lVx = 0, lVy = 0, lVz = 0;
                scalar lW = 0, lCx = 0, lCy = 0, lCz = 0;

                #pragma omp simd \
                    reduction(+:lR, lD, lS, lVx, lVy, lVz, lW, lCx, lCy, lCz)
                for (label j = b; j < e; ++j)
                {
                    const scalar dx = xi - x[j];
                    const scalar dy = yi - y[j];
                    const scalar dz = zi - z[j];
                    const scalar r2 = dx*dx + dy*dy + dz*dz;

                    // F = fNum/fDen, 1/(rho_a + rho_b) and, with the
                    // diffusion, 1/(r^2 + delta^2) from one division
                    scalar w, fNum, fDen;
                    sphKernels::evaluateQuotient
                    (
                        kernel, r2, w, fNum, fDen
                    );
                    scalar invFDen, invRhoSum, invR2Eta2 = 0;
                    if (DensityDiffusion)
                    {
                        reciprocals
                        (
                            fDen, rhoi + rho[j], r2 + eta2,
                            invFDen, invRhoSum, invR2Eta2
                        );
                    }
                    else
                    {
                        reciprocals
                        (
                            fDen, rhoi + rho[j], invFDen, invRhoSum
                        );
                    }
                    const scalar f = fNum*invFDen;

                    const scalar mj = m[j];
                    const scalar uxab = uxi - ux[j];
                    const scalar uyab = uyi - uy[j];
                    const scalar uzab = uzi - uz[j];

                    const scalar cr =
                        continuity
                        (
                            f,
                            (cvxi - cvx[j])*dx + (cvyi - cvy[j])*dy
                          + (cvzi - cvz[j])*dz
                        );
                    lR += mj*invEps[j]*cr;
                    aR[j - off] += mi*invEpsi*cr;

                    const scalar xc = xsph(w, invRhoSum);
                    lS += mj*xc;
                    aS[j - off] += mi*xc;
                    lVx -= mj*xc*uxab;
                    lVy -= mj*xc*uyab;
                    lVz -= mj*xc*uzab;
                    aVx[j - off] += mi*xc*uxab;
                    aVy[j - off] += mi*xc*uyab;
                    aVz[j - off] += mi*xc*uzab;

                    if (DensityDiffusion)
                    {
                        // Departure from the linear field: the
                        // hydrostatic one (molteniColagrossi), or
                        // the mean of the two renormalised
                        // gradients (deltaSPH, Antuono et al. 2010:
                        // psi_ab = 2 (rho_b - rho_a) r_ba/r^2
                        // - (<grad rho>_a + <grad rho>_b))
                        const scalar dRho =
                            Diffusion::departure
                            (
                                rhoIi - rhoI[j], dx, dy, dz, hx, hy, hz,
                                gxi + gx[j], gyi + gy[j], gzi + gz[j]
                            );
                        const scalar dc = dRho*diffusion(f, r2, invR2Eta2);
                        lD += mj*invRho[j]*dc;
                        aD[j - off] -= vi*dc;
                    }

                    if (Relaxation)
                    {
                        // Summation density and the centroid of the
                        // kernel's mass (r_a - r_b = (dx dy dz))
                        lW += mj*w;
                        aW[j - off] += mi*w;
                        lCx -= mj*w*dx;
                        lCy -= mj*w*dy;
                        lCz -= mj*w*dz;
                        aCx[j - off] += mi*w*dx;
                        aCy[j - off] += mi*w*dy;
                        aCz[j - off] += mi*w*dz;
                    }
                }

                sumR += lR;
                sumD += lD;
                sumS += lS;
                vx += lVx;
                vy += lVy;
                vz += lVz;
                sumW += lW;
                cx += lCx;
                cy += lCy;
                cz += lCz;
            }

            aR[i - off] += sumR;
            aVx[i - off] += vx;
            aVy[i - off] += vy;
            aVz[i - off] += vz;
            aS[i - off] += sumS;
            if (DensityDiffusion)
            {
                aD[i - off] += sumD;
            }
            if (Relaxation)
            {
                aW[i - off] += sumW;
                aCx[i - off] += cx;
                aCy[i - off] += cy;
                aCz[i - off] += cz;
            }
        }
    }

    // The kernel's own weight W(0) (the particle's part of sum m W)
    scalar w0 = 0, f0 = 0;
    kernel.evaluate(0, w0, f0);

    (this->*sweeps_.densityRates)(nT, DensityDiffusion, Relaxation, w0);
}


template<class Transport, class Form>
void Foam::sphCloud::densityRatesFromSums
(
    const label nT,
    const bool diffusion,
    const bool relaxation,
    const scalar w0
)
{
    // The models' functions called without virtual dispatch
    const Transport& tv = refCast<const Transport>(*transport_);
    const Form& pg = refCast<const Form>(*pressureGradient_);

    const label n = size();
    const scalar ddCoeff = 2*diffusion_->delta()*h_*eos_.c();
    const label cRelax = diffusion ? 6 : 5;
    const scalar invTau = relaxation ? 1/relaxation_->timeScale() : 0;
    const scalar dx3 = pow3(dx_);

    // Sum of the windows in thread order
    #pragma omp parallel for schedule(static) num_threads(nT) if(nT > 1)
    for (label i = 0; i < n; ++i)
    {
        // The transport velocity's correction from the XSPH sum and its
        // weight S_a
        dxsphNew_[i] =
            tv.Transport::correction
            (
                vector
                (
                    windows_.sum(nT, 1, i),
                    windows_.sum(nT, 2, i),
                    windows_.sum(nT, 3, i)
                ),
                windows_.sum(nT, 4, i)
            );

        // The form's rate from the continuity sum, with the drift of
        // this sweep's packed velocities
        const scalar sumR = pg.Form::continuityRate
        (
            windows_.sum(nT, 0, i),
            eps_[i],
            rho_[i],
            vector(sux_[i], suy_[i], suz_[i]) + dxsphNew_[i],
            gradEps_.size() ? &gradEps_[i] : nullptr
        );
        drhodt_[i] =
            diffusion
          ? sumR + ddCoeff*eps_[i]*windows_.sum(nT, 5, i)
          : sumR;

        if (relaxation)
        {
            // Towards the summation density (summationDensityRelaxation)
            const scalar sw = windows_.sum(nT, cRelax, i) + mass_[i]*w0;
            drhodt_[i] += relaxation_->rate
            (
                sw,
                vector
                (
                    windows_.sum(nT, cRelax + 1, i),
                    windows_.sum(nT, cRelax + 2, i),
                    windows_.sum(nT, cRelax + 3, i)
                ),
                mass_[i], rho_[i], eps_[i], h_, dx3, invTau
            );
        }
    }
}


template<class Kernel, class Diffusion>
void Foam::sphCloud::forceSweepOf()
{
    const Kernel& kernel = refCast<const Kernel>(*kernel_);
    if (!Diffusion::renormalised)
    {
        forceSweep<Kernel, false, false>(kernel);
        return;
    }

    // M_a due: see deltaSPH's renormalisationInterval
    const bool moments =
        sweepsSinceMoments_ < 0
     || sweepsSinceMoments_ + 1 >= diffusion_->renormalisationInterval()
     || invMoments_.size() != size();
    sweepsSinceMoments_ = moments ? 0 : sweepsSinceMoments_ + 1;

    moments
      ? forceSweep<Kernel, true, true>(kernel)
      : forceSweep<Kernel, true, false>(kernel);
}


template<class Kernel, bool RenormalisedGradient, bool SumMoments>
void Foam::sphCloud::forceSweep(const Kernel& kernel)
{
    using namespace sphPairTerms;

    const label n = size();
    const scalar R = kernel.support() + cells_.maxDisplacement();

    const scalar nu = nu_;
    const scalar eta2 = eta2_;
    const vector g = g_;

    const scalar* __restrict__ x = sx_.cdata();
    const scalar* __restrict__ y = sy_.cdata();
    const scalar* __restrict__ z = sz_.cdata();
    const scalar* __restrict__ ux = sux_.cdata();
    const scalar* __restrict__ uy = suy_.cdata();
    const scalar* __restrict__ uz = suz_.cdata();
    const scalar* __restrict__ invRho = sInvRho_.cdata();
    const scalar* __restrict__ P = sP_.cdata();
    const scalar* __restrict__ m = mass_.cdata();
    const scalar* __restrict__ invEps = sInvEps_.cdata();
    const scalar* __restrict__ rhoI =
        RenormalisedGradient ? sRhoI_.cdata() : invRho;

    // Accumulators: acceleration x y z (, with the gradient: G_a =
    // sum_b V_b (rho_b - rho_a) grad_a W_ab x y z, and with SumMoments the
    // moments M_a = sum_b V_b (r_b - r_a) grad_a W_ab xx xy xz yy yz zz,
    // the identity in the bulk)
    const label nT =
        windows_.setup
        (
            n, pairThreads(), cells_, R,
            SumMoments ? 12 : RenormalisedGradient ? 6 : 3
        );

    #pragma omp parallel num_threads(nT) if(nT > 1)
    for
    (
        label t = pairWindows::threadIndex();
        t < nT;
        t += pairWindows::threadCount()
    )
    {
        const label off = windows_.begin(t);
        label rBegin[sortedCellList::maxRanges];
        label rEnd[sortedCellList::maxRanges];
        scalar* __restrict__ aX = windows_.window(t, 0);
        scalar* __restrict__ aY = windows_.window(t, 1);
        scalar* __restrict__ aZ = windows_.window(t, 2);
        scalar* __restrict__ aGx = RenormalisedGradient ? windows_.window(t, 3) : aX;
        scalar* __restrict__ aGy = RenormalisedGradient ? windows_.window(t, 4) : aX;
        scalar* __restrict__ aGz = RenormalisedGradient ? windows_.window(t, 5) : aX;
        scalar* __restrict__ aMxx = SumMoments ? windows_.window(t, 6) : aX;
        scalar* __restrict__ aMxy = SumMoments ? windows_.window(t, 7) : aX;
        scalar* __restrict__ aMxz = SumMoments ? windows_.window(t, 8) : aX;
        scalar* __restrict__ aMyy = SumMoments ? windows_.window(t, 9) : aX;
        scalar* __restrict__ aMyz = SumMoments ? windows_.window(t, 10) : aX;
        scalar* __restrict__ aMzz = SumMoments ? windows_.window(t, 11) : aX;

        for (label i = off; i < windows_.begin(t + 1); ++i)
        {
            const scalar xi = x[i];
            const scalar yi = y[i];
            const scalar zi = z[i];
            const scalar uxi = ux[i];
            const scalar uyi = uy[i];
            const scalar uzi = uz[i];
            const scalar invRhoi = invRho[i];
            const scalar Pi = P[i];
            const scalar mi = m[i];
            const scalar invEpsi = invEps[i];
            const scalar rhoIi = RenormalisedGradient ? rhoI[i] : 0;
            const scalar vi = RenormalisedGradient ? mi*invRhoi : 0;

            scalar ax = 0, ay = 0, az = 0;
            scalar Gx = 0, Gy = 0, Gz = 0;
            scalar Mxx = 0, Mxy = 0, Mxz = 0, Myy = 0, Myz = 0, Mzz = 0;

            // Each pair once: the partners after i in storage order
            const label nr =
                cells_.partnerRanges
                (
                    i, point(xi, yi, zi), R, rBegin, rEnd
                );
            for (label r = 0; r < nr; ++r)
            {
                const label b = rBegin[r];
                const label e = rEnd[r];

                scalar lAx = 0, lAy = 0, lAz = 0;
                scalar lGx = 0, lGy = 0, lGz = 0;
                scalar lMxx = 0, lMxy = 0, lMxz = 0;
                scalar lMyy = 0, lMyz = 0, lMzz = 0;

                #pragma omp simd reduction(+:lAx, lAy, lAz, lGx, lGy, \
                    lGz, lMxx, lMxy, lMxz, lMyy, lMyz, lMzz)
                for (label j = b; j < e; ++j)
                {
                    const scalar dx = xi - x[j];
                    const scalar dy = yi - y[j];
                    const scalar dz = zi - z[j];
                    const scalar r2 = dx*dx + dy*dy + dz*dz;

                    // F = fNum/fDen and 1/(r^2 + delta^2) from one
                    // division
                    scalar w, fNum, fDen;
                    sphKernels::evaluateQuotient
                    (
                        kernel, r2, w, fNum, fDen
                    );
                    scalar invFDen, invR2Eta2;
                    reciprocals(fDen, r2 + eta2, invFDen, invR2Eta2);
                    const scalar f = fNum*invFDen;

                    const scalar pc =
                        pressure(f, Pi, invEpsi, P[j], invEps[j]);
                    const scalar vc =
                        viscous(f, r2, nu, invRhoi, invRho[j], invR2Eta2);

                    const scalar gx = pc*dx + vc*(uxi - ux[j]);
                    const scalar gy = pc*dy + vc*(uyi - uy[j]);
                    const scalar gz = pc*dz + vc*(uzi - uz[j]);

                    const scalar mj = m[j];
                    lAx += mj*gx;
                    lAy += mj*gy;
                    lAz += mj*gz;
                    aX[j - off] -= mi*gx;
                    aY[j - off] -= mi*gy;
                    aZ[j - off] -= mi*gz;

                    if (RenormalisedGradient)
                    {
                        // Both sides get the same pair sums, each
                        // times the other's volume
                        const scalar vj = mj*invRho[j];
                        const scalar dr = (rhoI[j] - rhoIi)*f;
                        const scalar qx = dr*dx;
                        const scalar qy = dr*dy;
                        const scalar qz = dr*dz;
                        lGx += vj*qx;
                        lGy += vj*qy;
                        lGz += vj*qz;
                        aGx[j - off] += vi*qx;
                        aGy[j - off] += vi*qy;
                        aGz[j - off] += vi*qz;

                        if (SumMoments)
                        {
                            const scalar mx = -f*dx;
                            const scalar my = -f*dy;
                            const scalar mz = -f*dz;
                            const scalar mxx = mx*dx;
                            const scalar mxy = mx*dy;
                            const scalar mxz = mx*dz;
                            const scalar myy = my*dy;
                            const scalar myz = my*dz;
                            const scalar mzz = mz*dz;
                            lMxx += vj*mxx;
                            lMxy += vj*mxy;
                            lMxz += vj*mxz;
                            lMyy += vj*myy;
                            lMyz += vj*myz;
                            lMzz += vj*mzz;
                            aMxx[j - off] += vi*mxx;
                            aMxy[j - off] += vi*mxy;
                            aMxz[j - off] += vi*mxz;
                            aMyy[j - off] += vi*myy;
                            aMyz[j - off] += vi*myz;
                            aMzz[j - off] += vi*mzz;
                        }
                    }
                }

                ax += lAx;
                ay += lAy;
                az += lAz;
                Gx += lGx;
                Gy += lGy;
                Gz += lGz;
                Mxx += lMxx;
                Mxy += lMxy;
                Mxz += lMxz;
                Myy += lMyy;
                Myz += lMyz;
                Mzz += lMzz;
            }

            aX[i - off] += ax;
            aY[i - off] += ay;
            aZ[i - off] += az;
            if (RenormalisedGradient)
            {
                aGx[i - off] += Gx;
                aGy[i - off] += Gy;
                aGz[i - off] += Gz;
            }
            if (SumMoments)
            {
                aMxx[i - off] += Mxx;
                aMxy[i - off] += Mxy;
                aMxz[i - off] += Mxz;
                aMyy[i - off] += Myy;
                aMyz[i - off] += Myz;
                aMzz[i - off] += Mzz;
            }
        }
    }

    // Sum of the windows in thread order, into the velocity arrays of the
    // loop (no longer needed: see newAcceleration)
    #pragma omp parallel for schedule(static) num_threads(nT) if(nT > 1)
    for (label i = 0; i < n; ++i)
    {
        const vector a(fInt_[i]/mass_[i]);
        sux_[i] = windows_.sum(nT, 0, i) + g.x() + a.x();
        suy_[i] = windows_.sum(nT, 1, i) + g.y() + a.y();
        suz_[i] = windows_.sum(nT, 2, i) + g.z() + a.z();

        if (RenormalisedGradient)
        {
            // <grad rho>_a = M_a^-1 G_a, exact for a linear field where
            // the kernel is cut too (M_a is I in the bulk, about I/2 at a
            // face, I/8 at a corner).  Where the neighbours lie in a flat
            // or a thin set (spray: a few of them) M_a is near singular
            // and its inverse would amplify the noise of a few pairs;
            // there the plain sum G_a is used
            const vector G
            (
                windows_.sum(nT, 3, i), windows_.sum(nT, 4, i), windows_.sum(nT, 5, i)
            );
            if (SumMoments)
            {
                const symmTensor M
                (
                    windows_.sum(nT, 6, i), windows_.sum(nT, 7, i), windows_.sum(nT, 8, i),
                    windows_.sum(nT, 9, i), windows_.sum(nT, 10, i),
                    windows_.sum(nT, 11, i)
                );
                const scalar trM = tr(M);
                const scalar d = det(M);
                const bool invertible =
                    trM > deltaSPH::minRenormalisationTrace
                 && 27*d > deltaSPH::minRenormalisationIsotropy*pow3(trM);
                const symmTensor invM =
                    invertible ? inv(M, d) : symmTensor::I;
                if (invMoments_.size())
                {
                    invMoments_[i] = invM;
                }
                gradRho_[i] = invM & G;
            }
            else
            {
                gradRho_[i] = invMoments_[i] & G;
            }
        }
    }
}


template<class Kernel>
void Foam::sphCloud::shepardSweep()
{
    const Kernel& kernel = refCast<const Kernel>(*kernel_);
    const label n = size();
    const scalar R = kernel.support() + cells_.maxDisplacement();

    const scalar* __restrict__ x = sx_.cdata();
    const scalar* __restrict__ y = sy_.cdata();
    const scalar* __restrict__ z = sz_.cdata();
    const scalar* __restrict__ invRho = sInvRho_.cdata();
    const scalar* __restrict__ m = mass_.cdata();

    #pragma omp parallel for schedule(static) if(parallel())
    for (label i = 0; i < n; ++i)
    {
        const scalar xi = x[i];
        const scalar yi = y[i];
        const scalar zi = z[i];

        scalar sumM = 0, sumV = 0;

        label rBegin[sortedCellList::maxRanges];
        label rEnd[sortedCellList::maxRanges];
        const label nr =
            cells_.cellRanges(point(xi, yi, zi), R, 0, 0, rBegin, rEnd);
        for (label r = 0; r < nr; ++r)
        {
            const label e = rEnd[r];
            scalar lM = 0, lV = 0;

            #pragma omp simd reduction(+:lM, lV)
            for (label j = rBegin[r]; j < e; ++j)
            {
                const scalar dx = xi - x[j];
                const scalar dy = yi - y[j];
                const scalar dz = zi - z[j];
                const scalar r2 = dx*dx + dy*dy + dz*dz;

                scalar w, f;
                kernel.evaluate(r2, w, f);

                // sum m W and sum V W, the self pair included
                lM += m[j]*w;
                lV += m[j]*invRho[j]*w;
            }

            sumM += lM;
            sumV += lV;
        }

        // Written to drhodt_ as scratch; copied to rho_ by the caller
        drhodt_[i] = sumM/sumV;
    }
}


// ************************************************************************* //
