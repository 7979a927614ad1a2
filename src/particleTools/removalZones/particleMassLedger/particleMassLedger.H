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
    Foam::particleMassLedger

Description
    The mass balance book of one cloud: mass and number of particles
    present at the start (initial), fed since, and removed, per removal
    slot (the zones of particleRemovalZones, then outOfDomain) and per
    species, all cumulative.  With the particles still in the cloud it
    closes the balance

    \verbatim
        initial + fed = in cloud + sum over slots of removed
    \endverbatim

    for every species, which the particleMassFlow function object logs
    and checks.  Sums are compensated (Neumaier), so the books carry no
    more round-off than a single addition however many particles pass.

    The ledger is registered on Time as "<cloud>:massLedger" (so function
    objects find it) and written at write times, at full precision, as the
    dictionary <time>/<cloud>/massLedger; a run that starts from a time
    folder holding one continues its books (restarted() is then true).
    A cloud books its particles as initial only when the ledger was not
    read (a new run, or a restart from fields without a ledger).

    Recording is not thread-safe: clouds flag particles in parallel
    (particleRemovalZones::flag) and book them in a serial pass.

Usage
    In a cloud:
    \verbatim
        // construction, after the particles exist
        ledger_(runTime, name(), speciesNames, zones_.slotNames())
        if (!ledger_.restarted())
        {
            forAll(mass_, i) { ledger_.recordInitial(species_[i], mass_[i]); }
        }

        // feed:     ledger_.recordFed(speciesi, m);
        // removal:  ledger_.recordRemoved(zone[i], species_[i], mass_[i]);
        //           ledger_.recordRemoved(zones_.outOfDomain(), ...);
    \endverbatim

SourceFiles
    particleMassLedger.C

\*---------------------------------------------------------------------------*/

#ifndef particleMassLedger_H
#define particleMassLedger_H

#include "regIOobject.H"
#include "Time.H"
#include "wordList.H"
#include "scalarList.H"
#include "labelList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                     Class particleMassLedger Declaration
\*---------------------------------------------------------------------------*/

class particleMassLedger
:
    public regIOobject
{
public:

    //- One entry of the books: a compensated mass sum and a count
    class account
    {
        //- Running sum
        scalar sum_;

        //- Lost low-order part of the sum (Neumaier)
        scalar carry_;

        //- Number of particles
        label count_;

    public:

        //- Empty account
        account()
        :
            sum_(0),
            carry_(0),
            count_(0)
        {}

        //- Book one particle of mass m
        inline void add(const scalar m);

        //- Set from a stored mass and count
        void set(const scalar m, const label n)
        {
            sum_ = m;
            carry_ = 0;
            count_ = n;
        }

        //- Mass
        scalar mass() const
        {
            return sum_ + carry_;
        }

        //- Number of particles
        label count() const
        {
            return count_;
        }
    };


private:

    // Private Data

        //- Time
        const Time& time_;

        //- Name of the cloud
        const word cloudName_;

        //- Species names
        const wordList species_;

        //- Removal slot names (zones, then outOfDomain)
        const wordList slots_;

        //- Particles present at the start, per species
        List<account> initial_;

        //- Particles fed, per species
        List<account> fed_;

        //- Particles removed, per slot and species
        List<List<account>> removed_;

        //- Were the books read from the start time?
        bool restarted_;


    // Private Member Functions

        //- Read mass and count lists of one account group, matching the
        //  species by name
        void readAccounts
        (
            const dictionary& dict,
            const wordList& fileSpecies,
            List<account>& accounts
        );

        //- Write one account group as 'mass (...); count (...);'
        void writeAccounts(Ostream& os, const List<account>& accounts) const;

        //- Read the books from <startTime>/<cloud>/massLedger if present
        bool readBooks();

        //- Check indices (debug builds)
        inline void checkIndex(const label speciesi, const label sloti) const;


public:

    //- Runtime type information
    TypeName("particleMassLedger");


    // Static Data

        //- File name in <time>/<cloud>/
        static const word fileName;


    // Static Member Functions

        //- Name under which the ledger of a cloud is registered on Time
        static word registryName(const word& cloudName);


    // Constructors

        //- Construct for a cloud, its species and removal slots; reads
        //  <startTime>/<cloud>/massLedger if present
        particleMassLedger
        (
            const Time& runTime,
            const word& cloudName,
            const wordList& species,
            const wordList& slots
        );

        //- No copy construct
        particleMassLedger(const particleMassLedger&) = delete;

        //- No copy assignment
        void operator=(const particleMassLedger&) = delete;


    //- Destructor
    virtual ~particleMassLedger() = default;


    // Member Functions

        // Access

            //- Name of the cloud
            const word& cloudName() const
            {
                return cloudName_;
            }

            //- Species names
            const wordList& species() const
            {
                return species_;
            }

            //- Removal slot names (zones, then outOfDomain)
            const wordList& slots() const
            {
                return slots_;
            }

            //- Index of a species, -1 if none
            label findSpecies(const word& name) const;

            //- Index of a removal slot, -1 if none
            label findSlot(const word& name) const;

            //- Were the books read from the start time folder?
            bool restarted() const
            {
                return restarted_;
            }

            //- Initial account of a species
            const account& initial(const label speciesi) const
            {
                return initial_[speciesi];
            }

            //- Fed account of a species
            const account& fed(const label speciesi) const
            {
                return fed_[speciesi];
            }

            //- Removed account of a slot and species
            const account& removed
            (
                const label sloti,
                const label speciesi
            ) const
            {
                return removed_[sloti][speciesi];
            }


        // Balance

            //- Initial + fed mass of a species
            scalar suppliedMass(const label speciesi) const;

            //- Initial + fed count of a species
            label suppliedCount(const label speciesi) const;

            //- Mass removed in all slots
            scalar removedMass(const label speciesi) const;

            //- Count removed in all slots
            label removedCount(const label speciesi) const;

            //- Mass that should be in the cloud: supplied - removed
            scalar expectedMass(const label speciesi) const;

            //- Count that should be in the cloud
            label expectedCount(const label speciesi) const;


        // Book keeping (serial)

            //- Book a particle present at the start
            inline void recordInitial(const label speciesi, const scalar m);

            //- Book a fed particle
            inline void recordFed(const label speciesi, const scalar m);

            //- Book a removed particle
            inline void recordRemoved
            (
                const label sloti,
                const label speciesi,
                const scalar m
            );

            //- Empty the books
            void clear();


        // Write

            //- Print the books, one line per species
            void report(Ostream& os) const;

            //- Write the books as dictionary entries (full precision)
            virtual bool writeData(Ostream& os) const;

            //- Write <time>/<cloud>/massLedger (the registered name differs
            //  from the file name: one ledger per cloud)
            virtual bool writeObject
            (
                IOstream::streamFormat fmt,
                IOstream::versionNumber ver,
                IOstream::compressionType cmp,
                const bool valid
            ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#include "particleMassLedgerI.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
