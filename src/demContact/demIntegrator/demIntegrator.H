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
    Foam::demIntegrator

Description
    Velocity-Verlet time integration of the grains, sub-cycled within the
    solver's step Dt in n = ceil(Dt/dt_s) steps of dt = Dt/n:

    \f[
        v^{n+1/2} = v^n + \frac{dt}{2} a^n, \quad
        x^{n+1} = x^n + dt\, v^{n+1/2}, \quad
        v^{n+1} = v^{n+1/2} + \frac{dt}{2} a^{n+1}
    \f]

    with a = (F_c + F_ext)/m + g and likewise for the rotation
    (I = m d^2/10).  The contact laws see the predicted end-of-step
    velocities v^{n+1/2} + dt/2 a^n, the tangential spring the mid-step
    ones.

    Stable step dt_s, for the smallest grain of each species against every
    species and wall material:

    \f[
        dt_s = \min\left( f_R\, t_R,\; \frac{t_c(v_{ref})}{N_c} \right)
    \f]

    t_R the Rayleigh time of the grain, t_c the normal law's contact time
    at the reference speed v_ref = max(2 v_max + v_wall, 1e-3) (v_max the
    fastest grain or injection velocity, v_wall the fastest point of a
    moving wall).

    The sub-steps run in one OpenMP region: two barriers per step (after
    the drift, after the forces), the neighbour-list rebuilds on one
    thread.  Each grain is handled by the same thread in both loops
    (static schedule), so its second half kick follows its force directly.

Usage
    In constant/demProperties:
    \table
        Property         | Description                      | Required | Default
        subCycle         | sub-cycle within the solver step | no       | yes
        rayleighFraction | f_R                              | no       | 0.2
        nStepsPerContact | N_c                              | no       | 25
        maxDeltaT        | largest solver step [s]          | no       | VGREAT
    \endtable

    With subCycle no the solver's step is limited to dt_s (maxDeltaT()).

SourceFiles
    demIntegrator.C
    demIntegratorTemplates.C

\*---------------------------------------------------------------------------*/

#ifndef demIntegrator_H
#define demIntegrator_H

#include "Switch.H"
#include "pointField.H"
#include "dictionary.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

// Forward Declarations
class demCloud;

/*---------------------------------------------------------------------------*\
                        Class demIntegrator Declaration
\*---------------------------------------------------------------------------*/

class demIntegrator
{
public:

    //- The grains' fields the scheme advances and reads
    struct grainFields
    {
        UList<point>& x;
        UList<vector>& U;
        UList<vector>& omega;

        //- Mid-step velocities
        UList<vector>& Uh;
        UList<vector>& omegah;

        //- Predicted end-of-step velocities
        UList<vector>& Upred;
        UList<vector>& omegaPred;

        //- Contact force and torque, external force
        const UList<vector>& F;
        const UList<vector>& T;
        const UList<vector>& fExt;

        const UList<scalar>& mass;
        const UList<scalar>& d;
        const vector& g;
    };


private:

    // Private Data

        //- Sub-cycle within the solver's step
        Switch subCycle_;

        //- Fraction of the Rayleigh time
        scalar rayleighFraction_;

        //- Steps per contact duration
        scalar nStepsPerContact_;

        //- Largest solver step
        scalar maxOuterDeltaT_;

        //- Sub-cycles and step of the last setSteps
        label nSubCycles_;
        scalar deltaT_;


public:

    // Constructors

        //- Construct from constant/demProperties
        explicit demIntegrator(const dictionary& dict);


    // Member Functions

        //- Stable DEM step dt_s of the cloud's current state
        scalar stableDeltaT(const demCloud& cloud) const;

        //- Largest solver step: large when sub-cycling, else dt_s
        scalar maxDeltaT(const demCloud& cloud) const;

        //- Choose the sub-cycles of the solver step Dt for the stable step
        //  dtStable: n = ceil(Dt/dtStable), dt = Dt/n
        void setSteps(const scalar Dt, const scalar dtStable);

        //- Sub-cycles and DEM step of the last setSteps
        label nSubCycles() const
        {
            return nSubCycles_;
        }
        scalar deltaT() const
        {
            return deltaT_;
        }

        //- nSubCycles() velocity-Verlet steps of deltaT().
        //  movedTooFar(i, fraction): the lists of grain i are stale;
        //  rebuild(fraction): rebuild them (reorders the fields);
        //  force(i, dt, fraction, nPair, nWall): set F[i], T[i].
        //  Lists are rebuilt first if 'rebuild' or !listsValid.  Returns
        //  the pair and wall contacts of the last step.
        template<class MovedTooFar, class Rebuild, class Force>
        void subCycle
        (
            const grainFields& f,
            const label n,
            bool listsValid,
            const bool rebuild,
            const bool parallel,
            const MovedTooFar& movedTooFar,
            const Rebuild& rebuildLists,
            const Force& force,
            label& nPair,
            label& nWall
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#ifdef NoRepository
    #include "demIntegratorTemplates.C"
#endif

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
