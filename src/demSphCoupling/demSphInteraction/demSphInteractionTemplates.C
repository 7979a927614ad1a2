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

#include "demSphInteraction.H"
#include "mathematicalConstants.H"

// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<class Kernel>
void Foam::demSphInteraction::compute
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
    UList<vector>& Fg
)
{
    const label nf = xf.size();
    const label ng = xg.size();
    const scalar radius = kernel.support();
    if (radius != grainCells_.cellSize())
    {
        grainCells_.setCellSize(radius);
        fluidCells_.setCellSize(radius);
    }

    // DynamicList::setSize reallocates only above its capacity
    Vg_.setSize(ng);
    S_.setSize(ng);
    invS_.setSize(ng);
    wet_.setSize(ng);
    epsG_.setSize(ng);
    UfG_.setSize(ng);
    Fg_.setSize(ng);

    forAll(dg, i)
    {
        Vg_[i] = constant::mathematical::pi/6*dg[i]*dg[i]*dg[i];
    }

    // Neighbour search, both ways.  Both lists test the same squared
    // distance |xf - xg|^2 < radius^2, so they hold the same pairs.
    grainCells_.build(xg);
    fluidGrains_.buildCross(grainCells_, xg, xf, radius);
    fluidCells_.build(xf);
    grainFluid_.buildCross(fluidCells_, xf, xg, radius);

    Wfg_.setSize(fluidGrains_.nPairs());

    // Fluid fraction at the fluid particles, caching W_ai
    #pragma omp parallel for schedule(static)
    for (label a = 0; a < nf; ++a)
    {
        scalar solid = 0;
        for (label n = fluidGrains_.begin(a); n < fluidGrains_.end(a); ++n)
        {
            const label i = fluidGrains_.neighbours()[n];
            const scalar W = kernel.W(mag(xf[a] - xg[i]));
            Wfg_[n] = W;
            solid += Vg_[i]*W;
        }
        epsf[a] = max(1 - solid, epsMin);
    }

    // Shepard interpolation to the grains and the force on them
    #pragma omp parallel for schedule(static)
    for (label i = 0; i < ng; ++i)
    {
        scalar S = 0;
        scalar epsS = 0;
        vector US = Zero;
        for (label n = grainFluid_.begin(i); n < grainFluid_.end(i); ++n)
        {
            const label a = grainFluid_.neighbours()[n];
            const scalar VW = Vf[a]*kernel.W(mag(xf[a] - xg[i]));
            S += VW;
            epsS += VW*epsf[a];
            US += VW*Uf[a];
        }

        S_[i] = S;
        wet_[i] = force.wetness(S);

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

    // Reaction on the fluid, weights V_a W_ai / S_i (sum to 1 over a)
    #pragma omp parallel for schedule(static)
    for (label a = 0; a < nf; ++a)
    {
        vector f = Zero;
        for (label n = fluidGrains_.begin(a); n < fluidGrains_.end(a); ++n)
        {
            const label i = fluidGrains_.neighbours()[n];
            f -= (Vf[a]*Wfg_[n]*invS_[i])*Fg_[i];
        }
        fInt[a] = f;
    }
}

// ************************************************************************* //
