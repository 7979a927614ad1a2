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

#include "localAveraging.H"
#include "mathematicalConstants.H"
#include "boundBox.H"

// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<class Kernel, class OpenFraction>
void Foam::localAveraging::compute
(
    const Kernel& kernel,
    const scalar epsMin,
    const grainFluidForce& force,
    const UList<point>& xf,
    const UList<scalar>& Vf,
    const UList<vector>& Uf,
    const UList<point>& xg,
    const UList<scalar>& dg,
    const UList<vector>& Ug,
    UList<scalar>& epsf,
    UList<vector>& fInt,
    UList<vector>& Fg,
    const OpenFraction& openFraction
)
{
    const label nf = xf.size();
    const label ng = xg.size();
    const scalar radius = kernel.support();
    if (radius != grainCells_.cellSize())
    {
        grainCells_.setCellSize(radius);
    }

    // DynamicList::setSize reallocates only above its capacity
    Vg_.setSize(ng);
    S_.setSize(ng);
    invS_.setSize(ng);
    wet_.setSize(ng);
    epsG_.setSize(ng);
    UfG_.setSize(ng);
    Fg_.setSize(ng);
    grainStart_.setSize(ng + 1);

    forAll(dg, i)
    {
        Vg_[i] = constant::mathematical::pi/6*dg[i]*dg[i]*dg[i];
    }

    // Fluid particles that can see a grain: inside the grains' bounding
    // box grown by the support
    queryFluid_.clear();
    queryPoints_.clear();
    if (ng)
    {
        point lo(xg[0]), hi(xg[0]);
        for (const point& p : xg)
        {
            lo = min(lo, p);
            hi = max(hi, p);
        }
        const vector grow(vector::uniform(radius));
        const boundBox bb(lo - grow, hi + grow);
        forAll(xf, a)
        {
            if (bb.contains(xf[a]))
            {
                queryFluid_.append(a);
                queryPoints_.append(xf[a]);
            }
        }
        grainCells_.build(xg);
    }
    const label nq = queryFluid_.size();
    fluidGrains_.buildCross(grainCells_, xg, queryPoints_, radius);
    const label nPairs = nq ? fluidGrains_.nPairs() : 0;
    const labelList& nbr = fluidGrains_.neighbours();

    Wfg_.setSize(nPairs);

    // Fluid fraction: 1 away from the grains, the kernel sum near them
    // (W_ai cached per pair)
    #pragma omp parallel for schedule(static)
    for (label a = 0; a < nf; ++a)
    {
        epsf[a] = 1;
    }

    #pragma omp parallel for schedule(static)
    for (label q = 0; q < nq; ++q)
    {
        const label a = queryFluid_[q];
        scalar solid = 0;
        for (label n = fluidGrains_.begin(q); n < fluidGrains_.end(q); ++n)
        {
            const label i = nbr[n];
            const scalar W = kernel.W(mag(xf[a] - xg[i]));
            Wfg_[n] = W;
            solid += Vg_[i]*W;
        }
        epsf[a] = max(1 - solid, epsMin);
    }

    // Transpose to grain-to-fluid lists, in fluid order (counting sort)
    for (label i = 0; i <= ng; ++i)
    {
        grainStart_[i] = 0;
    }
    for (label n = 0; n < nPairs; ++n)
    {
        ++grainStart_[nbr[n] + 1];
    }
    for (label i = 0; i < ng; ++i)
    {
        grainStart_[i + 1] += grainStart_[i];
    }
    grainPair_.setSize(nPairs);
    grainFluid_.setSize(nPairs);
    grainFill_.setSize(ng);
    for (label i = 0; i < ng; ++i)
    {
        grainFill_[i] = grainStart_[i];
    }
    for (label q = 0; q < nq; ++q)
    {
        for (label n = fluidGrains_.begin(q); n < fluidGrains_.end(q); ++n)
        {
            const label k = grainFill_[nbr[n]]++;
            grainPair_[k] = n;
            grainFluid_[k] = queryFluid_[q];
        }
    }

    // Shepard interpolation to the grains and the force on them
    #pragma omp parallel for schedule(static)
    for (label i = 0; i < ng; ++i)
    {
        scalar S = 0;
        scalar epsS = 0;
        vector US = Zero;
        for (label k = grainStart_[i]; k < grainStart_[i + 1]; ++k)
        {
            const label a = grainFluid_[k];
            const scalar VW = Vf[a]*Wfg_[grainPair_[k]];
            S += VW;
            epsS += VW*epsf[a];
            US += VW*Uf[a];
        }

        // A wall's cut of the kernel is no lack of fluid (Shepard sum of
        // the open part); interpolations stay normalised by S itself
        S_[i] =
            force.needsOpenFraction(S, dg[i]) ? S/openFraction(xg[i]) : S;
        wet_[i] = force.wetness(S_[i], dg[i]);

        if (wet_[i] > 0)
        {
            invS_[i] = 1/S;
            epsG_[i] = max(epsS*invS_[i], epsMin);
            UfG_[i] = US*invS_[i];
            Fg_[i] = force.F(dg[i], epsG_[i], UfG_[i] - Ug[i], wet_[i]);
        }
        else
        {
            // Dry: no exchange
            invS_[i] = 0;
            epsG_[i] = 1;
            UfG_[i] = Ug[i];
            Fg_[i] = Zero;
        }
        Fg[i] = Fg_[i];
    }

    // Reaction on the fluid, weights V_a W_ai / S_i (sum to 1 over a): the
    // same products V_a W_ai as in S_i
    #pragma omp parallel for schedule(static)
    for (label a = 0; a < nf; ++a)
    {
        fInt[a] = Zero;
    }

    #pragma omp parallel for schedule(static)
    for (label q = 0; q < nq; ++q)
    {
        const label a = queryFluid_[q];
        vector f = Zero;
        for (label n = fluidGrains_.begin(q); n < fluidGrains_.end(q); ++n)
        {
            const label i = nbr[n];
            f -= (Vf[a]*Wfg_[n]*invS_[i])*Fg_[i];
        }
        fInt[a] = f;
    }
}


template<class Kernel>
void Foam::localAveraging::fluidFractionGradient
(
    const Kernel& kernel,
    const scalar epsMin,
    const UList<point>& xf,
    const UList<point>& xg,
    const UList<scalar>& epsf,
    UList<vector>& gradEps
) const
{
    const label nf = xf.size();
    const label nq = queryFluid_.size();
    const labelList& nbr = fluidGrains_.neighbours();

    #pragma omp parallel for schedule(static)
    for (label a = 0; a < nf; ++a)
    {
        gradEps[a] = Zero;
    }

    #pragma omp parallel for schedule(static)
    for (label q = 0; q < nq; ++q)
    {
        const label a = queryFluid_[q];
        if (epsf[a] <= epsMin)
        {
            continue;       // the floor is flat
        }
        vector g = Zero;
        for (label n = fluidGrains_.begin(q); n < fluidGrains_.end(q); ++n)
        {
            const label i = nbr[n];
            const vector r(xf[a] - xg[i]);
            g -= (Vg_[i]*kernel.F(mag(r)))*r;
        }
        gradEps[a] = g;
    }
}


// ************************************************************************* //
