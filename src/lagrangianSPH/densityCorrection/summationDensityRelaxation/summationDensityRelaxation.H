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
    Foam::summationDensityRelaxation

Description
    Relaxation of the bulk's density towards its summation density,
    added to the continuity where the kernel is full:
    \verbatim
        D rhoBar_a/Dt += w_a (rhoSum_a - rhoBar_a)/tau
        rhoSum_a = sum_b m_b W_ab/S_lattice
        w_a = max(1 - o_a/o_max, 0) clip((n_a - 0.3)/0.2)
              clip((eps_a - eps_min)/(1 - eps_min))
    \endverbatim
    S_lattice = sum_b W_ab dx^3 over the initial lattice (0.9973 for the
    cubic spline at h = 1.3 dx, so the lattice at rest has rhoSum = rho0),
    o_a = |sum_b m_b (r_b - r_a) W_ab|/(h sum_b m_b W_ab) the centroid
    offset of the kernel's mass (0 in the bulk, 0.011 one spacing below a
    free surface or a repulsive wall, 0.24 on it), n_a the particle's
    kernel sum per lattice sum (few neighbours: a drop, a splash), and
    clip() to [0, 1].  A density diffusion moves density without moving
    particles, so over many acoustic periods the bulk's density drifts
    from its spacing; this ties the pressure to the spacing on the time
    scale tau, which should be well above the acoustic period L/c.  Not in
    beds of grains (eps below eps_min), whose fluid particles keep no
    spacing that eps would set.

Usage
    In constant/sphProperties (off without the entry):
    \verbatim
    densityRelaxation
    {
        timeScale           0.2;    // tau, s
        maxCentroidOffset   0.1;    // optional, o_max in (0, 1]
        minFluidFraction    0.95;   // optional, eps_min in [0, 1)
    }
    \endverbatim

SourceFiles
    summationDensityRelaxation.C

\*---------------------------------------------------------------------------*/

#ifndef summationDensityRelaxation_H
#define summationDensityRelaxation_H

#include "dictionary.H"
#include "vector.H"
#include "sphKernel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                 Class summationDensityRelaxation Declaration
\*---------------------------------------------------------------------------*/

class summationDensityRelaxation
{
    // Private Data

        //- Time scale tau (0: off)
        scalar timeScale_;

        //- Centroid offset at which it stops acting
        scalar maxOffset_;

        //- Fluid fraction below which it stops acting
        scalar minFluidFraction_;

        //- sum_b W_ab dx^3 over the initial lattice
        scalar latticeKernelSum_;


public:

    // Constructors

        //- Construct from constant/sphProperties for a kernel and the
        //  lattice spacing dx
        summationDensityRelaxation
        (
            const dictionary& sphDict,
            const sphKernel& kernel,
            const scalar dx
        );


    // Member Functions

        //- Is it on?
        bool active() const
        {
            return timeScale_ > 0;
        }

        //- The time scale
        scalar timeScale() const
        {
            return timeScale_;
        }

        //- The kernel summed over the lattice
        scalar latticeKernelSum() const
        {
            return latticeKernelSum_;
        }

        //- The rate of particle a from its sums sw = sum_b m_b W_ab (the
        //  self pair included) and c = sum_b m_b (r_b - r_a) W_ab, its
        //  mass, density and fluid fraction; invTau = 1/timeScale()
        inline scalar rate
        (
            const scalar sw,
            const vector& c,
            const scalar m,
            const scalar rhoBar,
            const scalar eps,
            const scalar h,
            const scalar dx3,
            const scalar invTau
        ) const
        {
            const scalar offset = mag(c)/(h*sw);
            const scalar numberRatio = sw*dx3/(latticeKernelSum_*m);
            const scalar weight =
                max(1 - offset/maxOffset_, scalar(0))
               *min(max((numberRatio - 0.3)/0.2, scalar(0)), scalar(1))
               *min
                (
                    max
                    (
                        (eps - minFluidFraction_)
                       /(1 - minFluidFraction_ + VSMALL),
                        scalar(0)
                    ),
                    scalar(1)
                );
            return weight*invTau*(sw/latticeKernelSum_ - rhoBar);
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
