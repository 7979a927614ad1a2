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
    Foam::functionObjects::particleMassFlow

Group
    grpUtilitiesFunctionObjects

Description
    Mass balance of the particle clouds of dempsphFoam, the way the paper
    analyses its drum separator: per species (water, PET, PP, ...), the
    mass present at the start and fed since, the mass in the clouds (the
    drum), the mass removed in every remove zone (SRZ, FRZ, ...) and
    out of the domain, all cumulative; the mass flow rates fed and removed
    over a moving time window (g/s); the purity of a species in a zone,
    by default the paper's PET purity in the sink remove zone
    \verbatim
        purity_PET = m_PET,SRZ/(m_PET,SRZ + m_PP,SRZ)
    \endverbatim
    and, per species, the imbalance
    \verbatim
        imbalance = in drum - (initial + fed - removed in all zones)
    \endverbatim
    which is zero to round-off: the mass in the drum is summed over the
    particles present, the rest comes from the books of the clouds
    (particleMassLedger).

    Written to postProcessing/<name>/<startTime>/massFlow.dat (masses in
    g, rates in g/s, purity in %) and counts.dat (numbers of particles:
    those balance exactly).  The rate window is restartable: its samples
    are written at full precision with each time folder
    (<time>/uniform/functionObjects/<name>.samples).

    The clouds are found by name on Time (sphCloud "fluid", demCloud
    "grains"), their books as "<cloud>:massLedger".

Usage
    system/controlDict:
    \verbatim
    functions
    {
        massFlow
        {
            type            particleMassFlow;
            libs            (dempsphFunctionObjects);
            clouds          (fluid grains);     // optional, default shown
            species         (water PET PP);     // optional, default: all
            window          1;                  // s, rate window
            purity
            {
                zone        SRZ;                // optional, defaults shown
                species     PET;
                of          (PET PP);
            }
            writeControl    adjustableRunTime;
            writeInterval   0.05;
            writePrecision  12;
        }
    }
    \endverbatim

    Columns of massFlow.dat, per species s and removal slot z:
    s_initial, s_fed, s_inDrum, s_z ..., s_fed_rate, s_z_rate ...,
    s_imbalance; then purity_<species>_<zone> (%, nan while nothing is
    in the zone).  counts.dat: n_s_initial, n_s_fed, n_s_inDrum, n_s_z ...

SourceFiles
    particleMassFlow.C

\*---------------------------------------------------------------------------*/

#ifndef functionObjects_particleMassFlow_H
#define functionObjects_particleMassFlow_H

#include "stateFunctionObject.H"
#include "writeFile.H"
#include "particleMassLedger.H"
#include "DynamicList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace functionObjects
{

/*---------------------------------------------------------------------------*\
                      Class particleMassFlow Declaration
\*---------------------------------------------------------------------------*/

class particleMassFlow
:
    public stateFunctionObject,
    public writeFile
{
    // Private Data

        //- Names of the clouds
        wordList cloudNames_;

        //- Species to log (empty: all species of the clouds' books)
        wordList speciesNames_;

        //- Rate window (s)
        scalar window_;

        //- Purity: zone, species and the species it is measured against
        word purityZone_;
        word puritySpecies_;
        wordList purityOf_;

        //- Columns laid out (on the first write, when the clouds exist)
        bool initialised_;

        //- Per column group: cloud index (into cloudNames_) and species
        //  index in its ledger
        labelList groupCloud_;
        labelList groupSpecies_;

        //- Ledger found for each cloud
        boolList hasLedger_;

        //- Purity terms: (group, slot) of the numerator and denominator
        label purityGroup_;
        label puritySlot_;
        labelList purityOfGroups_;

        //- Counts file
        autoPtr<OFstream> countsFilePtr_;

        //- Samples of the cumulative fed and removed masses (g) for the
        //  rates: times, and per sample the values in column order
        DynamicList<scalar> sampleTimes_;
        DynamicList<scalarList> sampleValues_;


    // Private Member Functions

        //- Ledger of a cloud, nullptr if none
        const particleMassLedger* ledger(const label cloudi) const;

        //- Mass and number per species of the particles of a cloud, in
        //  the order of its ledger's species; false if the cloud is absent
        bool tally
        (
            const label cloudi,
            const particleMassLedger& books,
            scalarList& mass,
            labelList& count
        ) const;

        //- Lay out the columns and write the headers
        void initialise();

        //- Cumulative fed and removed masses (g) in column order
        scalarList cumulative() const;

        //- Rates (g/s) of the cumulative values over the window, and
        //  store the sample
        scalarList rates(const scalarList& values);

        //- File of the window's samples in a time folder
        fileName samplesFile(const word& timeName) const;

        //- Write the samples at full precision to the current time
        //  folder (at write times, for restarts)
        void writeSamples() const;

        //- Read the samples of the start time; false if none
        bool readSamples();


public:

    //- Runtime type information
    TypeName("particleMassFlow");


    // Constructors

        //- Construct from Time and dictionary
        particleMassFlow
        (
            const word& name,
            const Time& runTime,
            const dictionary& dict
        );

        //- No copy construct
        particleMassFlow(const particleMassFlow&) = delete;

        //- No copy assignment
        void operator=(const particleMassFlow&) = delete;


    //- Destructor
    virtual ~particleMassFlow() = default;


    // Member Functions

        //- Read the settings
        virtual bool read(const dictionary& dict);

        //- Keep the window's samples at write times
        virtual bool execute();

        //- Log one row
        virtual bool write();

        //- Print the final balance
        virtual bool end();
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace functionObjects
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
