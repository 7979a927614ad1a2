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
    Foam::demCloud

Description
    The grains: DEM spheres with diameter, density, material (species),
    translation and rotation, in contact with each other and with the STL
    walls; a regIOobject registered on Time as "grains", so that
    runTime.write() writes its restart state to <time>/grains/ and a VTK
    file to VTK/grains_<timeIndex>.vtp.

    The cloud owns the grains' fields (structure of arrays) and its parts:

      - the contact laws, run-time selectable: normal (hertz, hooke),
        damping (tsuji, none), tangential (mindlin, none), rolling (none,
        constantTorque), acting on a contactPair with pair properties
        mixed from the two materials (contactPropertyTable); per grain

        \f[
            F_i = \sum_j (F_n n + F_t)_{ij} + \sum_w (F_n n + F_t)_{iw}
        \f]

        summed in the order of the partners' global ids, then of the
        walls' candidate triangles (results independent of the storage
        order and the thread count), F_n = max(F_e + F_d, 0);
      - demNeighbourLists: the Verlet lists of grains and wall triangles;
      - contactHistory: the tangential springs of pair and wall contacts;
      - demIntegrator: the sub-cycled velocity Verlet and its stable step;
      - demInjectionModel: the injectors; grains leaving the domain box or
        entering a removal zone (particleRemovalZones) are deleted, and
        the initial, fed and removed mass per slot and species is booked in
        a particleMassLedger ("grains:massLedger") that the
        particleMassFlow function object reads.

    External force per grain fExt() (set by the coupling, held over the
    step) and gravity from constant/g.

Usage
    constant/demProperties:
    \table
        Property        | Description                        | Required | Default
        materials       | per material: E, nu, e, mu, rho    | yes      |
        normalModel     | hertz or hooke                     | yes      |
        dampingModel    | tsuji or none                      | yes      |
        tangentialModel | mindlin or none                    | yes      |
        rollingModel    | none or constantTorque             | no       | none
        interactions    | pair e, mu (contactPropertyTable)  | no       |
        domain          | min, max: grains outside removed   | no       | walls and injectors + 10 %
        removeZones     | removal zones (or removalZones)    | no       |
        injection       | injectors (demInjectionModel)      | no       |
        writeVTK        | write VTK/grains_<timeIndex>.vtp   | no       | yes
    \endtable
    and those of demNeighbourLists (neighbourSkin) and demIntegrator
    (subCycle, rayleighFraction, nStepsPerContact, maxDeltaT).

    \verbatim
    normalModel         hertz;
    dampingModel        tsuji;
    tangentialModel     mindlin;
    mindlinCoeffs       { damping yes; }
    materials
    {
        glass { E 1e8; nu 0.2; e 0.9; mu 0.2; rho 2500; }
        steel { E 2e11; nu 0.3; e 0.9; mu 0.2; }
    }
    injection { pour { ... } }
    \endverbatim

SourceFiles
    demCloud.C
    demCloudForces.C
    demCloudIO.C
    demCloudI.H

\*---------------------------------------------------------------------------*/

#ifndef demCloud_H
#define demCloud_H

#include "regIOobject.H"
#include "IOdictionary.H"
#include "DynamicField.H"
#include "wallList.H"
#include "vtkParticleWriter.H"
#include "normalContactModel.H"
#include "dampingModel.H"
#include "tangentialContactModel.H"
#include "rollingResistanceModel.H"
#include "contactPropertyTable.H"
#include "contactHistory.H"
#include "demNeighbourLists.H"
#include "demIntegrator.H"
#include "demInjectionModel.H"
#include "particleRegion.H"
#include "particleRemovalZones.H"
#include "particleMassLedger.H"
#include "Switch.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                          Class demCloud Declaration
\*---------------------------------------------------------------------------*/

class demCloud
:
    public regIOobject
{
public:

    //- Fewer grains than this run the loops on one thread (the OpenMP
    //  start-up costs more than it saves)
    static label minParallelSize;


private:

    // Private Data

        //- Time
        const Time& time_;

        //- Walls
        const wallList& walls_;

        //- Settings (constant/demProperties)
        const dictionary dict_;


        // Models

            List<demMaterial> materials_;
            wordList speciesNames_;
            autoPtr<normalContactModel> normal_;
            autoPtr<dampingModel> damping_;
            autoPtr<tangentialContactModel> tangential_;
            autoPtr<rollingResistanceModel> rolling_;
            autoPtr<contactPropertyTable> pairs_;

            //- Material index of each wall
            labelList wallMaterial_;

            //- Gravity
            vector g_;


        // Grains (structure of arrays)

            DynamicList<label> id_;
            DynamicField<point> x_;
            DynamicField<vector> U_;
            DynamicField<vector> omega_;
            DynamicField<scalar> d_;
            DynamicField<scalar> rho_;
            DynamicField<scalar> mass_;
            DynamicList<label> species_;

            //- Contact force and torque of the last evaluation
            DynamicField<vector> F_;
            DynamicField<vector> T_;

            //- External force (coupling)
            DynamicField<vector> fExt_;

            //- Mid-step velocities (work)
            DynamicField<vector> Uh_;
            DynamicField<vector> omegah_;

            //- Predicted end-of-step velocities (work)
            DynamicField<vector> Upred_;
            DynamicField<vector> omegaPred_;

            //- Next global id
            label nextId_;


        // Parts

            //- Verlet lists of grains and wall triangles
            demNeighbourLists lists_;

            //- Tangential springs of the contacts
            contactHistory history_;

            //- Sub-cycled velocity Verlet
            demIntegrator integrator_;

            //- Lists must be rebuilt before the next force evaluation
            bool rebuild_;


        // Injection and removal

            PtrList<demInjectionModel> injectors_;

            //- Domain box (grains outside are removed)
            boundBox domain_;

            //- Removal zones (particleRemovalZones: 'removeZones' or
            //  'removalZones')
            autoPtr<particleRemovalZones> zones_;

            //- Mass books: initial, fed, removed per slot (zones, then
            //  outOfDomain) and species; registered as "grains:massLedger"
            autoPtr<particleMassLedger> ledger_;

            //- Zone of each grain (work)
            labelList zoneOf_;

            //- Grains kept by remove() (work, reused every step)
            DynamicList<label> keep_;


        // Statistics of the last force evaluation

            label nPairContacts_;
            label nWallContacts_;

        // Throughput since the start of the run

            //- Wall time in evolve() [s]
            scalar evolveTime_;

            //- Wall time of it in the neighbour-list rebuilds [s] (on one
            //  thread: the others wait)
            scalar rebuildTime_;

            //- CPU time (all threads) in evolve() [s]
            scalar evolveCpuTime_;

            //- Particle-steps done (grains times DEM steps)
            scalar nParticleSteps_;


        // Output

            Switch writeVTK_;
            mutable vtkParticleWriter vtk_;


    // Private Member Functions

        //- Read materials and models
        void readModels();

        //- Read gravity from constant/g (zero if absent)
        void readGravity();

        //- Read injectors, domain and removal zones
        void readInjectionAndRemoval();

        //- Read the restart state of the start time, if any
        void readState();

        //- Append one grain
        label append
        (
            const label id,
            const point& x,
            const vector& U,
            const vector& omega,
            const scalar d,
            const scalar rho,
            const label species
        );

        //- Keep the grains of 'order' in that order (all arrays)
        void gather(const labelUList& order);

        //- Rebuild the neighbour lists (reorders storage, remaps history)
        //  and the wall candidates (walls placed at fraction of the step)
        void rebuildNeighbours(const scalar fraction);

        //- Contact force and torque of grain i (F_[i], T_[i]); fraction
        //  places moving walls within the outer step; counts the contacts
        void particleForce
        (
            const label i,
            const scalar dt,
            const scalar fraction,
            label& nPair,
            label& nWall
        );

        //- Inject the grains due by now
        void inject();

        //- Remove grains outside the domain or inside removal zones
        void remove();


public:

    //- Runtime type information
    TypeName("demCloud");


    // Constructors

        //- Construct from constant/demProperties and the restart state of
        //  the start time
        demCloud(const Time& runTime, const wallList& walls);

        //- Construct from a dictionary (tests, utilities); the restart
        //  state of the start time is read if present
        demCloud
        (
            const Time& runTime,
            const wallList& walls,
            const dictionary& dict
        );

        //- No copy construct
        demCloud(const demCloud&) = delete;

        //- No copy assignment
        void operator=(const demCloud&) = delete;


    //- Destructor
    virtual ~demCloud() = default;


    // Member Functions

        // Access

            //- Number of grains
            inline label size() const;

            inline const labelUList& ids() const;
            inline const pointField& positions() const;
            inline const vectorField& U() const;
            inline const vectorField& omega() const;
            inline const scalarField& d() const;
            inline const scalarField& rho() const;
            inline const scalarField& mass() const;
            inline const labelUList& species() const;

            //- Contact force and torque of the last step
            inline const vectorField& contactForce() const;
            inline const vectorField& contactTorque() const;

            //- External force per grain (writable; zero when uncoupled)
            inline vectorField& fExt();
            inline const vectorField& fExt() const;

            //- Species (material) names
            inline const wordList& speciesNames() const;

            //- Index of a species, -1 if none
            label speciesIndex(const word& name) const;

            //- Materials
            inline const UList<demMaterial>& materials() const;

            //- Pair properties
            inline const contactPropertyTable& pairProperties() const;

            //- Contact laws
            inline const normalContactModel& normalModel() const;
            inline const dampingModel& damping() const;
            inline const tangentialContactModel& tangentialModel() const;
            inline const rollingResistanceModel& rollingModel() const;

            //- Material index of each wall
            inline const labelList& wallMaterials() const;

            //- Gravity
            inline const vector& g() const;

            //- Walls
            inline const wallList& walls() const;


        // Removal accounting

            //- Mass books of the cloud (also on Time as "grains:massLedger")
            inline const particleMassLedger& ledger() const;

            //- Removal slots: the removal zones, then "outOfDomain"
            inline const wordList& removalZoneNames() const;

            //- Index of a removal slot, -1 if none
            label removalZoneIndex(const word& name) const;

            //- Cumulative mass removed [slot][species]
            List<scalarList> removedMass() const;

            //- Cumulative number removed [slot][species]
            List<labelList> removedNumber() const;


        // Statistics

            //- Translational plus rotational kinetic energy
            scalar kineticEnergy() const;

            //- Total linear momentum
            vector linearMomentum() const;

            //- Total angular momentum about the origin
            vector angularMomentum() const;

            //- Contacts (pair plus wall) per grain, last evaluation
            scalar contactsPerParticle() const;

            //- Pair and wall contacts of the last evaluation
            inline label nPairContacts() const;
            inline label nWallContacts() const;

            //- Sub-cycles and DEM step of the last evolve
            inline label nSubCycles() const;
            inline scalar deltaTDem() const;

            //- Number of neighbour-list rebuilds so far
            inline label nRebuilds() const;

            //- The injectors
            inline const PtrList<demInjectionModel>& injectors() const;

            //- Particle-steps per second of wall time in evolve() so far
            scalar particleStepsPerSecond() const;

            //- Particle-steps per second of CPU time (all threads)
            scalar particleStepsPerCpuSecond() const;

            //- Domain box
            inline const boundBox& domain() const;


        // Edit

            //- Add a grain (tests, utilities); species by index; returns
            //  its global id
            label addParticle
            (
                const point& x,
                const vector& U,
                const vector& omega,
                const scalar d,
                const label species
            );


        // Evolution

            //- Largest solver step: large when DEM sub-cycles, otherwise
            //  the stable DEM step
            scalar maxDeltaT() const;

            //- Advance from t - deltaT to t (deltaT = runTime.deltaTValue())
            void evolve();


        // Write

            //- Write VTK/grains_<timeIndex>.vtp
            void writeVTK() const;

            //- Write the restart state to <time>/grains/ and the VTK file
            virtual bool writeObject
            (
                IOstream::streamFormat fmt,
                IOstream::versionNumber ver,
                IOstream::compressionType cmp,
                const bool valid
            ) const;

            //- Not used (the fields are written separately)
            virtual bool writeData(Ostream&) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#include "demCloudI.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
