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
    Foam::demSphCoupling

Description
    Two-way coupling of the SPH fluid (sphCloud "fluid") and the DEM grains
    (demCloud "grains") by the local averaging technique of Markauskas,
    Kruggel-Emden & Scherer (section "Fluid-solid interaction"):

      - fluid fraction at each fluid particle, eps_a = 1 - sum_i V_i W_ai,
        bounded below by epsMin, into fluid.eps() (the fluid's equation of
        state uses rhoBar/(eps rho0)), and its gradient
        -sum_i V_i grad_a W_ai (zero at the floor) into fluid.gradEps() (the
        fluid's continuity and the drift of eps between updates, see
        sphCloud's pressureGradient fluidDensity);
      - fluid fraction and velocity at each grain by Shepard interpolation,
        eps_i = sum_a eps_a V_a W_ai / sum_a V_a W_ai (likewise u_f);
      - interaction force on each grain F_int = F_D/eps - V_i rho_f g with
        the selected drag law, into grains.fExt();
      - its reaction on the fluid with the weights
        V_a W_ai / sum_b V_b W_bi, into fluid.fInt(), so that the exchanged
        momentum sums to zero.

    V_a = m_a/rhoBar_a, W the fluid's kernel.  Grains near the free surface
    get a fraction w of the force from the Shepard sum S_i = sum_a V_a W_ai
    (wetnessModel: submergedFraction or shepardRamp); dry grains (w = 0)
    exchange nothing.  Near the grains' walls S_i is divided by the open
    fraction of the kernel, 1 - gamma(d) at the nearest wall's distance d
    (kernelCutFraction), so that a grain on a wall under water gets its
    full buoyancy.  The numerics live in localAveraging (plain arrays,
    tested alone).

    holdFluidDensity (sphCloud's pressureGradient fluidDensity only): at
    each update the fluid's rhoBar_a is scaled by eps_new/eps_old, so that
    the grains' motion through a fluid particle's kernel does not compress
    the fluid (the grains get F_D/eps - V rho_f g, model B: they do no work
    against the fluid's pressure).  The fluid's mass is never changed.

    update() is called once per fluid step, after ++runTime and before
    fluid.evolve() and grains.evolve(): the forces of the state at the start
    of the step act over the whole step (the DEM sub-cycles hold them
    fixed).  With updateInterval N the exchange is recomputed every N fluid
    steps and held in between (keep N dt far below the grains' drag
    relaxation time m/K); the count restarts at the first step after each
    write time, so that a restarted run updates on the same steps.  A fluid
    created with initialFluid fluidFractionFromGrains gets the fluid
    fraction of the grains at construction.

    With writeFields the grain-side state of the last exchange goes to
    <time>/coupling/ at write times: id, eps, Uf, Fint, wetness, in the
    grains' storage order of that exchange (diagnostics, not read on
    restart).

Usage
    constant/couplingProperties:
    \table
        Property            | Description                         | Required | Default
        dragModel           | diFelice, schillerNaumann or stokes | yes      |
        epsMin              | floor of the fluid fraction         | no       | 0.3
        wetness             | wetnessModel                        | no       | submergedFraction
        openFractionAtWalls | wetness of the open kernel at walls | no       | true
        updateInterval      | fluid steps per update              | no       | 1
        writeFields         | fields in <time>/coupling           | no       | true
        holdFluidDensity    | see above                           | no       | true
    \endtable

    epsMin bounds the drag (eps^(1 - chi), chi up to 3.7) and the fluid's
    equation of state (1/eps) where the point-sampled kernel sum scatters
    below random close packing (eps = 0.36) in a dense bed.

SourceFiles
    demSphCoupling.C

\*---------------------------------------------------------------------------*/

#ifndef demSphCoupling_H
#define demSphCoupling_H

#include "clockTime.H"
#include "IOdictionary.H"
#include "Time.H"
#include "dragModel.H"
#include "grainFluidForce.H"
#include "wetnessModel.H"
#include "localAveraging.H"
#include "kernelCutFraction.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

// Forward Declarations
class sphCloud;
class demCloud;

/*---------------------------------------------------------------------------*\
                        Class demSphCoupling Declaration
\*---------------------------------------------------------------------------*/

class demSphCoupling
{
    // Private Data

        //- Time
        const Time& time_;

        //- The fluid
        sphCloud& fluid_;

        //- The grains
        demCloud& grains_;

        //- constant/couplingProperties
        const IOdictionary dict_;

        //- Drag law
        autoPtr<dragModel> drag_;

        //- Floor of the fluid fraction
        const scalar epsMin_;

        //- Fraction of the fluid's kernel a plane cuts off (walls, the
        //  free surface)
        const kernelCutFraction kernelCut_;

        //- Wetness law
        autoPtr<wetnessModel> wetness_;

        //- Force on one grain
        const grainFluidForce force_;

        //- Write <time>/coupling/* at write times
        const bool writeFields_;

        //- Correct the wetness for the walls' cut of the kernel
        const bool openFractionAtWalls_;

        //- The exchange on plain arrays (owns the neighbour search)
        localAveraging exchange_;

        //- SPH volumes m_a/rhoBar_a of the fluid particles
        DynamicList<scalar> Vf_;

        //- Hold the fluid's own density at updates (see Usage)
        const bool holdFluidDensity_;

        //- Fluid fractions before an update
        DynamicList<scalar> epsOld_;

        //- Fluid steps per update
        const label updateInterval_;

        //- Fluid steps since the last update (-1: none yet)
        label stepsSinceUpdate_;

        //- The last step ended at a write time
        bool afterWrite_;

        //- Grain ids of the last update (the order of exchange_'s fields)
        DynamicList<label> idsAtUpdate_;

        //- Wall-clock seconds spent in update()
        scalar elapsed_;

        //- Number of updates
        label nUpdates_;

        //- Wall clock since construction
        clockTime wallClock_;


    // Private Member Functions


        //- The exchange of the current state (no timing, no output)
        void compute();

        //- Write the grain-side fields to <time>/coupling
        void write() const;

        //- The exchange with a concrete kernel type (W inlined)
        template<class Kernel>
        void exchange(const Kernel& kernel);


public:

    //- Runtime type information
    TypeName("demSphCoupling");


    // Constructors

        //- Construct from constant/couplingProperties for the two clouds
        demSphCoupling
        (
            const Time& runTime,
            sphCloud& fluid,
            demCloud& grains
        );

        //- No copy construct
        demSphCoupling(const demSphCoupling&) = delete;

        //- No copy assignment
        void operator=(const demSphCoupling&) = delete;


    //- Destructor
    virtual ~demSphCoupling() = default;


    // Member Functions

        //- The drag law
        const dragModel& drag() const
        {
            return *drag_;
        }

        //- Floor of the fluid fraction
        scalar epsMin() const
        {
            return epsMin_;
        }

        //- The force on one grain
        const grainFluidForce& force() const
        {
            return force_;
        }

        //- State of the last exchange (grain-side fields, pair count)
        const localAveraging& exchange() const
        {
            return exchange_;
        }

        //- Wall-clock seconds spent in update() so far
        scalar elapsedTime() const
        {
            return elapsed_;
        }

        //- Number of updates so far
        label nUpdates() const
        {
            return nUpdates_;
        }

        //- Exchange the interaction forces for the state at the start of
        //  the step, every updateInterval steps: sets fluid.eps(),
        //  fluid.gradEps(), fluid.fInt() and grains.fExt()
        void update();

        //- Print the time spent in the coupling and its share of the
        //  wall time since construction
        void report(Ostream& os) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
