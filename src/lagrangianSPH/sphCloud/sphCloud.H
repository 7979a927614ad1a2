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
    Foam::sphCloud

Description
    The fluid of dempsphFoam: weakly compressible SPH particles as the
    paper specifies (Markauskas, Kruggel-Emden & Scherer, "Governing
    equations of the fluid phase"), with the superficial density
    rhoBar = eps rho and the fluid fraction eps of the DEM coupling
    (eps = 1 and fInt = 0 without grains):
    \verbatim
        D rhoBar_a/Dt = sum_b m_b u_ab . grad_a W_ab       (+ diffusion)
        D u_a/Dt      = - sum_b m_b (p_a/rhoBar_a^2 + p_b/rhoBar_b^2)
                              grad_a W_ab
                        + sum_b m_b nu (rhoBar_a + rhoBar_b)/(rhoBar_a
                              rhoBar_b) (r_ab . grad_a W_ab)/(r_ab^2
                              + delta^2) u_ab
                        + g + fInt_a/m_a + f_wall
        p             = rho0 c^2/gamma [(rhoBar/(eps rho0))^gamma - 1]
        d r_a/dt      = u_a + eps_XSPH/max(1, S_a)
                              sum_b m_b/rhoHat_ab (u_b - u_a) W_ab
    \endverbatim
    delta = viscosityDelta h (Morris et al. 1997), rhoHat_ab the mean of
    the two densities, S_a = sum_b m_b/rhoHat_ab W_ab the XSPH weight
    (0.855 in the bulk at h = 1.3 dx: there this is the paper's XSPH;
    where particles crowd, in a bed of grains, the drift stays the convex
    combination of u_a and its neighbours' mean).  With xsphContinuity
    the continuity takes the drift u + xsph instead of u, so that the
    density follows the particles' spacing.

    The cloud owns the particles and its sub-models:
      - kernel (sphKernel), equation of state (taitEquationOfState);
      - densityDiffusion (none | molteniColagrossi | deltaSPH),
        summationDensityRelaxation, Shepard re-initialisation;
      - pressureGradient (fluidDensity | superficialDensity): the form of
        the pressure term and the continuity in a mixture;
      - transportVelocity (none | xsph | boundedXsph): the drift's XSPH
        correction;
      - sphWallModel: the repulsive STL walls, their time-step bound and
        drifts through a wall;
      - sphTimeStepControl: CFL, force, viscous and wall bounds;
      - sphStateCheck: the state that stops a run going bad;
      - sortedCellList and pairWindows (particleTools): storage in cell
        order, stencils of index ranges, deterministic thread windows.
    The two pair sweeps of a step are compiled for the run's kernel and
    diffusion (sphCloudSweeps.C): each pair is evaluated once and both
    particles updated, so results repeat exactly for a thread count and
    differ at round-off between thread counts.

    Time integration: Stoermer-Verlet (kick-drift-kick) with the density
    drifting like a position: symplectic and neutrally stable for the
    acoustic waves (a single sweep per step, Heun's method, amplifies them
    by (omega dt)^4/4 a step).  The rates a_n and xsph_n are restart
    state, so a restarted run continues bit for bit.
    \verbatim
        u(n+1/2) = u_n + dt/2 a_n
        r(n+1/2) = r_n + dt/2 (u(n+1/2) + xsph_n)
        Drho, xsph at (r(n+1/2), u(n+1/2))                 density sweep
        rho(n+1) = rho_n + dt Drho
        r(n+1)   = r(n+1/2) + dt/2 (u(n+1/2) + xsph)
        a(n+1)   at (r(n+1), rho(n+1), u(n+1/2) + dt/2 a_n)  force sweep
        u(n+1)   = u(n+1/2) + dt/2 a(n+1)
    \endverbatim

    Robustness: particles leaving the domain box or entering a remove
    zone are removed and booked in the mass ledger; a NaN or a density
    outside densityRange writes the state at the start of the failing
    step and stops with the time and the particle id.

Usage
    constant/sphProperties (the sub-models' entries are in their headers):
    \table
        Property         | Description                      | Required | Default
        kernel           | cubicSpline, wendlandC2          | yes |
        dx               | lattice spacing of the fluid     | yes |
        maxParticles     | most initial fluid particles (about 700 B each) | no | 5e7
        hdx              | h/dx                             | yes |
        rho0             | reference density                | yes |
        nu               | kinematic viscosity              | yes |
        maxVelocity      | c = 10 maxVelocity (or give c)   | yes |
        gamma            | Tait exponent                    | no  | 1
        transportVelocity | none, xsph, boundedXsph         | no  | boundedXsph
        xsph             | eps_XSPH in [0, 1]               | no  | 0.5
        xsphContinuity   | continuity with u + xsph         | no  | false
        viscosityDelta   | delta/h of the Morris term       | no  | 0.1
        pressureGradient | pressureGradient form            | no  | fluidDensity
        densityDiffusion | { type ...; } densityDiffusion   | no  | none
        densityRelaxation | summationDensityRelaxation      | no  | off
        densityReinitialisation | { interval N; } Shepard   | no  | off
        wallForce        | sphWallForce, see sphWallModel   | no  | monaghan
        timeStep         | sphTimeStepControl, sphWallModel | no  |
        neighbourSearch  | { skin 0.2; cellFactor 1; wallSkin 2; wallCacheSkin 0.5; } (in h) | no |
        domain           | { min ..; max ..; } removal box  | no  | walls' box + 10 %
        densityRange     | sphStateCheck: rho/(eps rho0)    | no  | (0.5 2)
        damping          | { endTime ..; timeScale ..; } settling | no |
        minParallelSize  | smaller clouds run on one thread | no  | 8192
        profiling        | time split at write times        | no  | false
        removeZones      | particleRemovalZones             | no  |
        feed             | latticeFeed chunks               | no  |
        initialFluid     | particleRegion dictionaries, with U, hydrostatic; wallClearance, wallClearanceAction push/drop, fluidFractionFromGrains | yes, for a new run |
    \endtable

    Restart fields (written at write times, full precision):
    <time>/fluid/{positions, U, rho, p, mass, eps, id, dUdt, drhodt, dxsph}
    and gradRho with deltaSPH.  VTK: VTK/fluid_<timeIndex>.vtp with U,
    rho, p, eps, id.

SourceFiles
    sphCloud.C
    sphCloudI.H
    sphCloudTimings.H
    sphCloudEvolve.C
    sphCloudStateCheck.C
    sphCloudIO.C
    sphCloudTemplates.C
    sphCloudSweeps.C

\*---------------------------------------------------------------------------*/

#ifndef sphCloud_H
#define sphCloud_H

#include "regIOobject.H"
#include <algorithm>
#include "Time.H"
#include "IOdictionary.H"
#include "pointField.H"
#include "scalarField.H"
#include "vectorField.H"
#include "symmTensorField.H"
#include "labelList.H"
#include "boundBox.H"
#include "Switch.H"
#include "Pair.H"
#include "cellLinkedList.H"
#include "sortedCellList.H"
#include "pairWindows.H"
#include "wallList.H"
#include "vtkParticleWriter.H"
#include "sphKernel.H"
#include "taitEquationOfState.H"
#include "sphWallModel.H"
#include "densityDiffusion.H"
#include "pressureGradient.H"
#include "transportVelocity.H"
#include "summationDensityRelaxation.H"
#include "sphTimeStepControl.H"
#include "sphStateCheck.H"
#include "sphCloudTimings.H"
#include "particleRemovalZones.H"
#include "particleMassLedger.H"
#include "latticeFeed.H"
#include "PtrList.H"
#include <functional>
#include "clockTime.H"
#include "cpuTime.H"

#ifdef _OPENMP
    #include <omp.h>
#endif

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                          Class sphCloud Declaration
\*---------------------------------------------------------------------------*/

class sphCloud
:
    public regIOobject
{
public:

    //- Wall-clock time split of evolve(), seconds
    typedef sphCloudTimings timings;


private:

    // Private Data

        //- Time
        const Time& time_;

        //- Walls (Monaghan force)
        const wallList& walls_;

        //- constant/sphProperties
        const IOdictionary dict_;


        // Model parameters

            //- Initial lattice spacing
            scalar dx_;

            //- Most particles the initial fluid may hold (entry
            //  maxParticles): a finer dx is refused before any allocation
            scalar maxParticles_;

            //- Smoothing length
            scalar h_;

            //- Kinematic viscosity
            scalar nu_;

            //- Transport velocity: the XSPH correction of the drift
            autoPtr<transportVelocity> transport_;

            //- (delta h)^2 of the Morris viscosity
            scalar eta2_;

            //- Density diffusion (run-time selectable)
            autoPtr<densityDiffusion> diffusion_;

            //- Force sweeps since the last sum of M_a (-1: due;
            //  densityDiffusion deltaSPH)
            label sweepsSinceMoments_;

            //- Gravity
            vector g_;

            //- Kernel
            autoPtr<sphKernel> kernel_;

            //- Equation of state
            taitEquationOfState eos_;

            //- Walls: force, time-step bound, drifts through a wall
            autoPtr<sphWallModel> wallModel_;

            //- Time-step criteria
            sphTimeStepControl timeStep_;

            //- The state check (densityRange)
            sphStateCheck stateCheck_;

            //- Shepard density re-initialisation every reinitInterval_
            //  steps (0: never)
            label reinitInterval_;

            //- Relaxation of the bulk's density towards its summation
            //  density sum_b m_b W_ab (densityRelaxation)
            autoPtr<summationDensityRelaxation> relaxation_;

            //- Settling: velocity relaxation until dampingEnd_
            scalar dampingEnd_;
            scalar dampingTimeScale_;

            //- Particles outside are removed (if hasDomain_)
            boundBox domain_;
            bool hasDomain_;

            //- Print the time split at write times
            bool profiling_;

            //- Form of the pressure term and the continuity in a mixture
            autoPtr<pressureGradient> pressureGradient_;

            //- The initial fluid waits for the fluid fraction of the grains
            //  (setInitialFluidFraction); its mass is not booked yet
            bool initialFluidFractionPending_;


        // Particle data (storage in cell order, see ids())

            //- Global particle ids
            labelList ids_;

            //- Positions
            pointField positions_;

            //- Velocities
            vectorField U_;

            //- Superficial densities
            scalarField rho_;

            //- Pressures
            scalarField p_;

            //- Masses
            scalarField mass_;

            //- Fluid fractions (set by the coupling)
            scalarField eps_;

            //- Interaction forces (set by the coupling)
            vectorField fInt_;

            //- Gradients of the fluid fraction (set by the coupling; empty
            //  without one: 24 B a particle that single-phase runs need not)
            vectorField gradEps_;

            //- Rates: acceleration of the last force sweep, density rate and
            //  XSPH velocity correction of the last density sweep
            vectorField dUdt_;
            scalarField drhodt_;
            vectorField dxsph_;

            //- Renormalised gradient of rhoBar/eps of the last force sweep
            //  (delta-SPH only, else empty): the density sweep of the next
            //  step subtracts its linear field
            vectorField gradRho_;

            //- M_a^-1 of the last sum of the moments, or I where M_a is
            //  not invertible (delta-SPH with renormalisationInterval > 1
            //  only, else empty)
            symmTensorField invMoments_;

            //- XSPH correction being evaluated (swapped with the above);
            //  the acceleration being evaluated is kept in the velocity
            //  arrays of the pair loop (newAcceleration)
            vectorField dxsphNew_;

        // Pair-loop data (unit-stride copies of the predicted state)

            scalarField sx_, sy_, sz_;
            scalarField sux_, suy_, suz_;

            //- Drift velocity u + xsph of the continuity (xsphContinuity)
            scalarField svx_, svy_, svz_;
            scalarField sInvRho_, sP_;

            //- 1/eps (pressureGradient fluidDensity) or 1
            scalarField sInvEps_;

            //- Intrinsic density rhoBar/eps (density diffusion only)
            scalarField sRhoI_;

            //- gradRho_ (delta-SPH only)
            scalarField sGx_, sGy_, sGz_;


        // Neighbour search and pair loops

            //- Storage in cell order, stencils of index ranges
            sortedCellList cells_;

            //- Thread windows of the symmetric pair loops
            pairWindows windows_;

            //- Clouds smaller than this run the loops on one thread
            //  (OpenMP barriers cost more than they save)
            label minParallelSize_;

            //- Cell list of support-sized cells on the current positions,
            //  for the coupling's cross queries (built on demand)
            mutable autoPtr<cellLinkedList> searchList_;
            mutable bool searchListValid_;

            //- The pair sweeps compiled for the kernel and the density
            //  diffusion of this run (sphCloudSweeps.C)
            struct sweepFunctions
            {
                void (sphCloud::*density)();
                void (sphCloud::*force)();
                void (sphCloud::*shepard)();
                void (sphCloud::*densityRates)
                (
                    const label, const bool, const bool, const scalar
                );
            };
            sweepFunctions sweeps_;


        // Statistics and output

            //- Particles removed for leaving the domain
            label nRemoved_;

            //- Called when a non-physical state stops the run, after the
            //  state at the start of the step was restored (the solver
            //  writes the case: writeLastGoodState)
            std::function<void()> onNonPhysicalState_;

            //- Time split (output is timed in the const write)
            mutable timings timings_;

            //- Wall-clock and CPU timers of the time split
            clockTime wallClock_;
            cpuTime cpuClock_;

            //- Resident memory before the particles were allocated, kB
            label baseMemory_;

            //- VTK writer
            mutable vtkParticleWriter vtk_;



        // Feed and removal

            //- Remove zones (optional 'removeZones' dictionary)
            particleRemovalZones zones_;

            //- Feeds of fluid particles in chunks (optional 'feed')
            PtrList<latticeFeed> feeds_;

            //- Mass balance books (initial, fed, removed per zone)
            autoPtr<particleMassLedger> ledger_;

            //- Zone of each particle after the drift (-1: none)
            labelList zone_;

            //- Global id of the next particle made
            label nextId_;


    // Private Member Functions

        //- Read the model parameters
        void readParameters();

        //- Fill the initial fluid from the initialFluid dictionary
        void createInitialFluid();

        //- Read the restart fields of the start time; false if absent
        bool readRestart();

        //- Size the per-particle work arrays to the particle count
        void resizeWork();

        //- Size (and pad) the pair-loop arrays
        void resizePairData(const label n);

        //- Bin the particles, drop those outside the domain (if asked),
        //  reorder storage into cell order and rebuild the grid
        void rebuild(const bool removeOutside);

        //- Permute every per-particle field by the order of cells_
        void permuteAll(const label n);

        //- Acceleration of the last force sweep (before the kick that
        //  stores it in dUdt_)
        vector newAcceleration(const label i) const
        {
            return vector(sux_[i], suy_[i], suz_[i]);
        }

        //- Whether the particle loops run in parallel (minParallelSize_)
        bool parallel() const
        {
            return size() >= minParallelSize_;
        }

        //- Threads for the pair loops: one below minParallelSize_
        label pairThreads() const;

        //- Fill the pair-loop arrays: positions, the velocity U +
        //  dtPredict dUdt, the density (and for the force sweep the
        //  pressure terms), with padding past the last particle
        void pack(const scalar dtPredict, const bool forces);

        //- fluidDensity form: eps of particle i follows its drift d
        //  through the grains' field (linear, with the gradient the
        //  coupling set) until the coupling's next update, so that the
        //  equation of state sees the same eps change as the continuity
        //  (a fluid fraction one step late acts as a delayed spring of
        //  stiffness ~ rho0 c^2 |grad eps|/(eps^2 rho h), which the
        //  leapfrog amplifies at a rate of ~ its square times dt/2)
        inline void driftEps(const label i, const vector& d)
        {
            if (gradEps_.size())
            {
                eps_[i] = min(max(eps_[i] + (gradEps_[i] & d), 0.01), 1.0);
            }
        }

        //- Continuity and XSPH sweep: drhodt_ and dxsphNew_, with the
        //  density diffusion's pair term (densityDiffusion::pairTerm)
        template<class Kernel, class Diffusion, bool Relaxation>
        void densitySweep(const Kernel& kernel);

        //- The density rates and XSPH corrections from the summed
        //  windows of nT threads (the transport velocity's correction,
        //  the pressure form's continuity, the diffusion's and the
        //  relaxation's terms), W(0) = w0
        template<class Transport, class Form>
        void densityRatesFromSums
        (
            const label nT,
            const bool diffusion,
            const bool relaxation,
            const scalar w0
        );

        //- densitySweep with or without the density relaxation
        template<class Kernel, class Diffusion>
        void densitySweepOf();

        //- Pressure and viscous sweep: the new acceleration (with gravity
        //  and fInt) into sux_, suy_, suz_ (see newAcceleration); with
        //  RenormalisedGradient also the renormalised gradient of
        //  rhoBar/eps into gradRho_, with SumMoments after summing M_a
        //  afresh (else with invMoments_ of the last sum)
        template<class Kernel, bool RenormalisedGradient, bool SumMoments>
        void forceSweep(const Kernel& kernel);

        //- Force sweep for the kernel and the density diffusion
        template<class Kernel, class Diffusion>
        void forceSweepOf();

        //- Shepard-filtered density sum m W/sum V W into drhodt_
        template<class Kernel>
        void shepardSweep();

        //- The sweeps compiled for this run's kernel and diffusion
        sweepFunctions selectSweeps() const;

        //- Re-initialise the density with the Shepard filter
        void reinitialiseDensity();

        //- The pair sweeps with their timings
        void calcDensityRates();
        void calcForces();

        //- Index of the first particle with a bad state, -1 if none
        label findBadParticle(const scalar dtHalf) const;

        //- Check the state at the start of a step (as the coupling left
        //  it); write it and stop naming the first bad particle
        void checkStart() const;

        //- Undo this step (kick, drifts, density), write the state and
        //  stop
        void failStep(const label bad, const scalar dt);

        //- Call onNonPhysicalState_ (the state at the start of the step,
        //  lastGood, is restored) and say where the state went
        string lastGoodStateWritten(const word& lastGood) const;

        //- Append the feed chunks due in this step (before the kick)
        void injectFeed();

        //- Write the restart fields to a time folder
        void writeFields(const word& timeName) const;

        //- Write the VTK file of the current time
        void writeVTK() const;

        //- Resident memory, kB (VmRSS or VmHWM of /proc/self/status)
        static label memoryKB(const word& key);

        //- Wall-clock seconds since construction
        double now() const
        {
            return wallClock_.elapsedTime();
        }

        //- CPU seconds of the process since construction, all threads
        //  (for timings on a shared machine)
        double cpuNow() const
        {
            return cpuClock_.elapsedCpuTime();
        }


public:

    //- Runtime type information
    TypeName("sphCloud");


    // Constructors

        //- Construct from constant/sphProperties and either the restart
        //  fields of the start time or the initial fluid of the dictionary
        sphCloud(const Time& runTime, const wallList& walls);

        //- No copy construct
        sphCloud(const sphCloud&) = delete;

        //- No copy assignment
        void operator=(const sphCloud&) = delete;


    //- Destructor
    virtual ~sphCloud();


    // Member Functions

        // Access

            //- Number of particles
            inline label size() const;

            //- Global particle ids (stable; storage order is not)
            inline const labelList& ids() const;

            //- Positions
            inline const pointField& positions() const;

            //- Velocities
            inline const vectorField& U() const;

            //- Velocities, writable (initial conditions, tests; call
            //  updateRates() after editing the state)
            inline vectorField& U();

            //- Superficial densities
            inline const scalarField& rho() const;

            //- Superficial densities, writable (see U())
            inline scalarField& rho();

            //- Pressures
            inline const scalarField& p() const;

            //- Masses
            inline const scalarField& mass() const;

            //- Fluid fractions
            inline const scalarField& eps() const;

            //- Fluid fractions, set by the coupling before evolve()
            inline scalarField& eps();

            //- Interaction forces on the fluid particles
            inline const vectorField& fInt() const;

            //- Interaction forces, set by the coupling before evolve()
            inline vectorField& fInt();

            //- Gradients of the fluid fraction, set by the coupling before
            //  evolve() (continuity of the fluidDensity form)
            inline vectorField& gradEps();

            //- Acceleration of the last evaluation
            inline const vectorField& dUdt() const;

            //- Density rate of the last evaluation
            inline const scalarField& drhodt() const;

            //- XSPH velocity correction of the last evaluation (the drift
            //  is U + xsphCorrection)
            inline const vectorField& xsphCorrection() const;

            //- Renormalised gradient of rhoBar/eps of the last force sweep
            //  (densityDiffusion deltaSPH; empty otherwise)
            inline const vectorField& densityGradient() const;

            //- Smoothing length
            inline scalar h() const;

            //- Initial particle spacing
            inline scalar dx() const;

            //- Reference density
            inline scalar rho0() const;

            //- Speed of sound
            inline scalar c() const;

            //- Kinematic viscosity
            inline scalar nu() const;

            //- Gravity
            inline const vector& g() const;

            //- Kernel
            inline const sphKernel& kernel() const;

            //- Equation of state
            inline const taitEquationOfState& eos() const;

            //- Particles removed so far for leaving the domain
            inline label nRemoved() const;

            //- Drifts through a wall undone so far in this run
            inline label nWallCrossings() const;

            //- Mass balance books
            inline const particleMassLedger& ledger() const;

            //- Remove zones
            inline const particleRemovalZones& removalZones() const;

            //- Time split of evolve()
            inline const timings& timing() const;

            //- Cell list of the current positions with cells of the kernel
            //  support (for cross queries of the coupling; rebuilt on the
            //  first call after the particles moved)
            const cellLinkedList& cellList() const;

            //- Threads of the pair loops (1 below minParallelSize)
            label nThreads() const
            {
                return pairThreads();
            }

            //- Mean number of neighbours within the support (O(N) pass)
            scalar meanNeighbours() const;


        // Evolution

            //- Largest stable time step: acoustic CFL, viscous and force
            //  criteria
            scalar maxDeltaT() const;

            //- Advance from t - deltaT to t (call after ++runTime)
            void evolve();

            //- Recompute the rates at the current state (after editing it)
            void updateRates();

            //- Set what is done when a non-physical state stops the run,
            //  after the state at the start of the step was restored and
            //  before the fatal error (the solver writes the case)
            void onNonPhysicalState(const std::function<void()>& f)
            {
                onNonPhysicalState_ = f;
            }

            //- Is the initial fluid waiting for the grains' fluid fraction
            //  (initialFluid fluidFractionFromGrains, a new run)?
            bool initialFluidFractionPending() const
            {
                return initialFluidFractionPending_;
            }

            //- Give the initial fluid the fluid fraction eps (storage
            //  order) of the grains: mass and density times eps, books
            //  the initial mass, recomputes the rates (fInt() as set)
            void setInitialFluidFraction(const scalarField& eps);

            //- After the coupling has written new fluid fractions over
            //  epsOld (storage order): scale rhoBar by eps/epsOld, so that
            //  the fluid's own density rhoBar/eps (and its pressure) does
            //  not jump when grains move through a particle's kernel
            //  (fluidDensity form only; mass unchanged)
            void holdFluidDensity(const UList<scalar>& epsOld);


        // Write

            //- Print a summary line (particles, velocities, densities)
            void report(Ostream& os) const;

            //- Print the time split and the memory use
            void reportTimings(Ostream& os) const;

            //- Write the restart fields and the VTK file
            virtual bool writeObject
            (
                IOstream::streamFormat fmt,
                IOstream::versionNumber ver,
                IOstream::compressionType cmp,
                const bool valid
            ) const;

            //- Not used (fields are written separately)
            virtual bool writeData(Ostream&) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#include "sphCloudI.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
