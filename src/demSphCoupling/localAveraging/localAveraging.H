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

Class
    Foam::localAveraging

Description
    The local-averaging exchange between SPH fluid particles (a, b) and DEM
    grains (i) of Markauskas et al., on plain arrays (no clouds, no I/O), so
    that it can be tested on its own:

      - fluid fraction at each fluid particle, with a floor epsMin:
            eps_a = max(1 - sum_i V_i W_ai, epsMin)
      - Shepard interpolation to each grain, with S_i = sum_a V_a W_ai:
            eps_i = sum_a eps_a V_a W_ai / S_i
            u_i   = sum_a u_a V_a W_ai / S_i
      - interaction force on the grain (grainFluidForce):
            F_i = w(S_i/o_i) (F_D/eps_i - V_i rho_f g)
        with o_i in [1/2, 1] the open fraction of the grain's kernel that
        the walls leave (1 - kernelCutFraction of the nearest wall), given by
        the caller and asked only where it can change w
      - its reaction on the fluid:
            f_a = - sum_i V_a W_ai / S_i F_i

    Since sum_a V_a W_ai / S_i = 1, the exchanged momentum sums to zero to
    round-off.  Grains with w(S_i) = 0 (dry) exchange nothing and see
    eps_i = 1, u_i = v_i.

    V_a = m_a/rho_bar_a is the SPH volume of a fluid particle (rho_bar the
    superficial density), so S_i is the kernel-weighted amount of fluid
    around the grain: ~1 in the bulk, ~1/2 on a free surface, 0 in air.

    Neighbour search: the grains are binned in a cellLinkedList with cells
    of the kernel support; only the fluid particles inside the grains'
    bounding box grown by the support are queried (a cross neighbourList;
    the others see no grain: eps = 1, no force), which matters because the
    cell list clamps far query points into its boundary cells.  The
    grain-to-fluid lists are the transpose of the fluid-to-grain ones (a
    counting sort in fluid order), so both sides use the same pairs and the
    same cached W_ai.  All force loops are gathers over a fixed neighbour
    order (OpenMP static schedule), so the results do not depend on the
    thread count.  Storage grows only: no allocation once the particle and
    pair counts have peaked.

SourceFiles
    localAveraging.C
    localAveragingTemplates.C

\*---------------------------------------------------------------------------*/

#ifndef localAveraging_H
#define localAveraging_H

#include "cellLinkedList.H"
#include "neighbourList.H"
#include "grainFluidForce.H"
#include "DynamicList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                       Class localAveraging Declaration
\*---------------------------------------------------------------------------*/

class localAveraging
{
    // Private Data

        //- Grains binned, searched from the fluid particles
        cellLinkedList grainCells_;

        //- Fluid particles queried (inside the grains' grown box): their
        //  indices and positions
        DynamicList<label> queryFluid_;
        DynamicList<point> queryPoints_;

        //- Grains within the kernel support of each queried fluid particle
        neighbourList fluidGrains_;

        //- W_ai for each pair of fluidGrains_ (CSR order)
        DynamicList<scalar> Wfg_;

        //- Transpose: for each grain (CSR offsets grainStart_) its pairs
        //  (index into fluidGrains_) and fluid particles, in fluid order
        DynamicList<label> grainStart_;
        DynamicList<label> grainPair_;
        DynamicList<label> grainFluid_;

        //- Fill cursors of the transpose
        DynamicList<label> grainFill_;

        //- Grain volumes V_i
        DynamicList<scalar> Vg_;

        //- Shepard sums S_i at the grains
        DynamicList<scalar> S_;

        //- 1/S_i, zero for dry grains
        DynamicList<scalar> invS_;

        //- Wetness w(S_i)
        DynamicList<scalar> wet_;

        //- Fluid fraction at the grains
        DynamicList<scalar> epsG_;

        //- Fluid velocity at the grains
        DynamicList<vector> UfG_;

        //- Interaction force on the grains
        DynamicList<vector> Fg_;


public:

    //- The open fraction without walls: every kernel is whole
    struct noWalls
    {
        scalar operator()(const point&) const
        {
            return 1;
        }
    };


    // Constructors

        //- Construct empty (storage is sized by the first compute)
        localAveraging();


    // Member Functions

        //- Search radius of the last compute (the kernel support)
        scalar radius() const
        {
            return grainCells_.cellSize();
        }

        //- Exchange: given the fluid (positions xf, SPH volumes Vf,
        //  velocities Uf) and the grains (positions xg, diameters dg,
        //  velocities Ug), set the fluid fraction epsf and the interaction
        //  force per fluid particle fInt, and the interaction force per
        //  grain Fg.  Kernel has scalar W(r) const and scalar support()
        //  const (an sphKernel or a concrete one).  Near walls,
        //  openFraction(x) in [1/2, 1] is the share of a kernel at x that
        //  the walls leave open (default: no walls); it is called from
        //  OpenMP threads (must be thread-safe) and only for grains whose
        //  wetness it can change (grainFluidForce::needsOpenFraction).
        template<class Kernel, class OpenFraction = noWalls>
        void compute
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
            const OpenFraction& openFraction = OpenFraction()
        );


        //- Gradient of the fluid fraction at the fluid particles of the
        //  last compute, grad eps_a = -sum_i V_i grad_a W_ai (zero where
        //  eps_a is at the floor epsMin or no grain is near).  Kernel has
        //  scalar F(r) const = (dW/dr)/r.  Same pairs as compute().
        template<class Kernel>
        void fluidFractionGradient
        (
            const Kernel& kernel,
            const scalar epsMin,
            const UList<point>& xf,
            const UList<point>& xg,
            const UList<scalar>& epsf,
            UList<vector>& gradEps
        ) const;


        // Results at the grains of the last compute

            //- Shepard sums S_i, divided by the open fraction o_i where
            //  it was asked (what the wetness is taken of)
            const UList<scalar>& shepardSum() const
            {
                return S_;
            }

            //- Wetness w(S_i)
            const UList<scalar>& wetness() const
            {
                return wet_;
            }

            //- Fluid fraction eps_i
            const UList<scalar>& grainEps() const
            {
                return epsG_;
            }

            //- Fluid velocity u_i
            const UList<vector>& grainFluidVelocity() const
            {
                return UfG_;
            }

            //- Interaction force F_i
            const UList<vector>& grainForce() const
            {
                return Fg_;
            }

            //- Number of fluid-grain pairs within the support
            label nPairs() const
            {
                return fluidGrains_.nPairs();
            }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#ifdef NoRepository
    #include "localAveragingTemplates.C"
#endif

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
