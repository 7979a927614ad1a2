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
    The pair sweeps of sphCloud.

    Each particle i gathers over the index ranges of its cell stencil
    (forAllRanges): storage is in cell order, so every range is
    unit-stride and its loop is an OpenMP simd reduction (AVX-512 with
    -march=native), branch-free: pairs beyond the support and the self
    pair contribute exact zeros.  The sums of the ranges are added in a
    fixed order, so the result does not depend on the thread count.
    (A version with fixed 8-lane chunks and per-lane sums, which would
    save the per-range horizontal sums, was not vectorised by gcc 12.)

\*---------------------------------------------------------------------------*/

#include "sphCloud.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

template<class Type>
void Foam::sphCloud::permute(List<Type>& f, const label n)
{
    // Gather through a temporary (rebuilds are rare next to steps)
    List<Type> tmp(n);

    #pragma omp parallel for schedule(static)
    for (label k = 0; k < n; ++k)
    {
        tmp[k] = f[order_[k]];
    }
    f.transfer(tmp);
}


template<class Kernel, bool DensityDiffusion>
void Foam::sphCloud::densitySweep(const Kernel& kernel)
{
    const label n = size();
    const scalar R = kernel.support() + maxDisp_;

    const scalar xsphEps = xsphEps_;
    const scalar ddCoeff = 2*deltaSPH_*h_*eos_.c();
    const scalar eta2 = eta2_;

    // Hydrostatic density difference rho0 g.r_ab/c^2 (Fourtakas et al.
    // 2019), taken out of the diffused difference when asked for
    const vector hydro
    (
        ddHydrostatic_ ? eos_.rho0()*g_/sqr(eos_.c()) : vector::zero
    );
    const scalar hx = hydro.x();
    const scalar hy = hydro.y();
    const scalar hz = hydro.z();

    const scalar* __restrict__ x = sx_.cdata();
    const scalar* __restrict__ y = sy_.cdata();
    const scalar* __restrict__ z = sz_.cdata();
    const scalar* __restrict__ ux = sux_.cdata();
    const scalar* __restrict__ uy = suy_.cdata();
    const scalar* __restrict__ uz = suz_.cdata();
    const scalar* __restrict__ rho = srho_.cdata();
    const scalar* __restrict__ invRho = sInvRho_.cdata();
    const scalar* __restrict__ m = sm_.cdata();
    const scalar* __restrict__ invEps = sInvEps_.cdata();
    const scalar* __restrict__ rhoI = DensityDiffusion ? sRhoI_.cdata() : rho;

    #pragma omp parallel for schedule(static)
    for (label i = 0; i < n; ++i)
    {
        const scalar xi = x[i];
        const scalar yi = y[i];
        const scalar zi = z[i];
        const scalar uxi = ux[i];
        const scalar uyi = uy[i];
        const scalar uzi = uz[i];
        const scalar rhoi = rho[i];
        const scalar rhoIi = rhoI[i];

        scalar sR[simdWidth] = {};
        scalar sD[simdWidth] = {};
        scalar sVx[simdWidth] = {};
        scalar sVy[simdWidth] = {};
        scalar sVz[simdWidth] = {};

        forAllRanges
        (
            point(xi, yi, zi),
            R,
            [&](const label b, const label e)
            {
                scalar lR = 0, lD = 0, lVx = 0, lVy = 0, lVz = 0;

                #pragma omp simd reduction(+:lR, lD, lVx, lVy, lVz)
                for (label j = b; j < e; ++j)
                {
                        const scalar dx = xi - x[j];
                        const scalar dy = yi - y[j];
                        const scalar dz = zi - z[j];
                        const scalar r2 = dx*dx + dy*dy + dz*dz;

                        scalar w, f;
                        kernel.evaluate(r2, w, f);

                        const scalar mj = m[j];
                        const scalar uxab = uxi - ux[j];
                        const scalar uyab = uyi - uy[j];
                        const scalar uzab = uzi - uz[j];

                        // Continuity: m_b u_ab . grad_a W_ab (fluidDensity
                        // form: m_b/eps_b, see the header)
                        lR += mj*invEps[j]*f*(uxab*dx + uyab*dy + uzab*dz);

                        // XSPH: m_b/rhoHat_ab (u_b - u_a) W_ab
                        const scalar xc = 2*mj*w/(rhoi + rho[j]);
                        lVx -= xc*uxab;
                        lVy -= xc*uyab;
                        lVz -= xc*uzab;

                        if (DensityDiffusion)
                        {
                            // Molteni-Colagrossi: 2 V_b (rho_a - rho_b)
                            //   (r_ab . grad_a W_ab)/(r_ab^2 + delta^2)
                            const scalar dRho =
                                rhoIi - rhoI[j]
                              - (hx*dx + hy*dy + hz*dz);
                            lD += dRho*mj*invRho[j]*f*r2/(r2 + eta2);
                        }
                }

                sR[0] += lR;
                sD[0] += lD;
                sVx[0] += lVx;
                sVy[0] += lVy;
                sVz[0] += lVz;
            }
        );

        scalar sumR = 0, sumD = 0, vx = 0, vy = 0, vz = 0;
        for (label l = 0; l < simdWidth; ++l)
        {
            sumR += sR[l];
            sumD += sD[l];
            vx += sVx[l];
            vy += sVy[l];
            vz += sVz[l];
        }

        dxsphNew_[i] = xsphEps*vector(vx, vy, vz);
        if (pressureFluidDensity_)
        {
            // eps_a sum_b m_b/eps_b u_ab . grad W + rho_a dr_a/dt . grad eps_a:
            // the fluid density rhoBar/eps changes with the fluid's own
            // compression and with the grains' motion (eps at a fixed point),
            // not with the particle's drift through the eps field
            const scalar e = eps_[i];
            sumR =
                e*sumR
              + (rhoi/e)*((vector(uxi, uyi, uzi) + dxsphNew_[i]) & gradEps_[i]);
        }
        drhodt_[i] =
            DensityDiffusion ? sumR + ddCoeff*eps_[i]*sumD : sumR;
    }
}


template<class Kernel>
void Foam::sphCloud::forceSweep(const Kernel& kernel)
{
    const label n = size();
    const scalar R = kernel.support() + maxDisp_;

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
    const scalar* __restrict__ invEps = sInvEps_.cdata();
    const scalar* __restrict__ m = sm_.cdata();

    #pragma omp parallel for schedule(static)
    for (label i = 0; i < n; ++i)
    {
        const scalar xi = x[i];
        const scalar yi = y[i];
        const scalar zi = z[i];
        const scalar uxi = ux[i];
        const scalar uyi = uy[i];
        const scalar uzi = uz[i];
        const scalar invRhoi = invRho[i];
        const scalar Pi = P[i];
        const scalar invEpsi = invEps[i];

        scalar sAx[simdWidth] = {};
        scalar sAy[simdWidth] = {};
        scalar sAz[simdWidth] = {};

        forAllRanges
        (
            point(xi, yi, zi),
            R,
            [&](const label b, const label e)
            {
                scalar lAx = 0, lAy = 0, lAz = 0;

                #pragma omp simd reduction(+:lAx, lAy, lAz)
                for (label j = b; j < e; ++j)
                {
                        const scalar dx = xi - x[j];
                        const scalar dy = yi - y[j];
                        const scalar dz = zi - z[j];
                        const scalar r2 = dx*dx + dy*dy + dz*dz;

                        scalar w, f;
                        kernel.evaluate(r2, w, f);

                        const scalar mj = m[j];

                        // Pressure (see pressurePair)
                        const scalar pc =
                            -mj*pressurePair(Pi, invEpsi, P[j], invEps[j])*f;

                        // Morris: m_b nu (1/rho_a + 1/rho_b)
                        //         (r_ab . grad_a W_ab)/(r_ab^2 + delta^2) u_ab
                        const scalar vc =
                            mj*nu*(invRhoi + invRho[j])*f*r2/(r2 + eta2);

                        lAx += pc*dx + vc*(uxi - ux[j]);
                        lAy += pc*dy + vc*(uyi - uy[j]);
                        lAz += pc*dz + vc*(uzi - uz[j]);
                }

                sAx[0] += lAx;
                sAy[0] += lAy;
                sAz[0] += lAz;
            }
        );

        scalar ax = 0, ay = 0, az = 0;
        for (label l = 0; l < simdWidth; ++l)
        {
            ax += sAx[l];
            ay += sAy[l];
            az += sAz[l];
        }

        dUdtNew_[i] = vector(ax, ay, az) + g + fInt_[i]/mass_[i];
    }
}


template<class Kernel>
void Foam::sphCloud::shepardSweep(const Kernel& kernel)
{
    const label n = size();
    const scalar R = kernel.support() + maxDisp_;

    const scalar* __restrict__ x = sx_.cdata();
    const scalar* __restrict__ y = sy_.cdata();
    const scalar* __restrict__ z = sz_.cdata();
    const scalar* __restrict__ invRho = sInvRho_.cdata();
    const scalar* __restrict__ m = sm_.cdata();

    #pragma omp parallel for schedule(static)
    for (label i = 0; i < n; ++i)
    {
        const scalar xi = x[i];
        const scalar yi = y[i];
        const scalar zi = z[i];

        scalar sM[simdWidth] = {};
        scalar sV[simdWidth] = {};

        forAllRanges
        (
            point(xi, yi, zi),
            R,
            [&](const label b, const label e)
            {
                scalar lM = 0, lV = 0;

                #pragma omp simd reduction(+:lM, lV)
                for (label j = b; j < e; ++j)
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

                sM[0] += lM;
                sV[0] += lV;
            }
        );

        scalar sumM = 0, sumV = 0;
        for (label l = 0; l < simdWidth; ++l)
        {
            sumM += sM[l];
            sumV += sV[l];
        }

        // Written to drhodt_ as scratch; copied to rho_ by the caller
        drhodt_[i] = sumM/sumV;
    }
}


// ************************************************************************* //
