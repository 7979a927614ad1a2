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
    Foam::functionObjects::leadingEdge

Group
    grpDempsphFunctionObjects

Description
    Leading edge (front) of a particle cloud along a direction: the SPH
    fluid (sphCloud) or the DEM grains (demCloud), found by name.  With the
    distance of a particle

        s = (x - origin) & direction + offset_p

    (offset_p = d/2 for a grain, dx/2 for a fluid particle with
    halfSpacing, dx the initial spacing, plus the entry offset):

      - front: the largest s of the particles that count: all of them, or
        for the fluid with minNeighbours > 0 those with at least
        minNeighbours other fluid particles within radius (a drop thrown
        ahead of the liquid layer is not the front the experimenter sees,
        Martin & Moyce 1952);
      - front_q: the q-quantile of s over all particles (q = 1: the
        largest), so that a few particles thrown ahead do not define it
        (Sun et al. 2013, the two-phase dam break).

    Output: postProcessing/<name>/<startTime>/<fileName>.dat with columns
    Time, front, front_q, nParticles, nAhead (particles beyond the front
    that were left out).  Nothing is written while the cloud is empty.

Usage
    system/controlDict functions:
    \verbatim
    waterFront
    {
        type            leadingEdge;
        libs            (dempsphFunctionObjects);
        cloud           fluid;          // or grains
        direction       (1 0 0);
        writeControl    timeStep;
        writeInterval   5;
    }
    \endverbatim

    \table
        Property      | Description                          | Required | Default
        cloud         | fluid or grains (the cloud's name)   | no       | fluid
        direction     | direction of the front (normalised)  | no       | (1 0 0)
        origin        | origin of the distance               | no       | (0 0 0)
        quantile      | q of front_q, in (0, 1]              | no       | 1
        halfSpacing   | fluid: add dx/2                      | no       | yes
        offset        | extra offset                         | no       | 0
        minNeighbours | fluid: neighbours of a counted one   | no       | 0
        radius        | fluid: neighbour radius              | no       | 1.5 dx
        fileName      | name of the .dat file                | no       | the type
    \endtable

    The type names particleFront and sphLeadingEdge select it too (and
    name the file after themselves).

SourceFiles
    leadingEdge.C

\*---------------------------------------------------------------------------*/

#ifndef functionObjects_leadingEdge_H
#define functionObjects_leadingEdge_H

#include "timeFunctionObject.H"
#include "writeFile.H"
#include "point.H"
#include "DynamicList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

// Forward Declarations
class sphCloud;

namespace functionObjects
{

/*---------------------------------------------------------------------------*\
                         Class leadingEdge Declaration
\*---------------------------------------------------------------------------*/

class leadingEdge
:
    public timeFunctionObject,
    public writeFile
{
    // Private Data

        //- Name of the cloud
        word cloudName_;

        //- Unit direction of the front
        vector direction_;

        //- Origin of the distance
        point origin_;

        //- Quantile of front_q (1: the largest)
        scalar quantile_;

        //- Fluid: add half the initial spacing
        bool halfSpacing_;

        //- Extra offset
        scalar offset_;

        //- Fluid: fewest neighbours of a particle that counts (0: any)
        label minNeighbours_;

        //- Fluid: neighbour radius, <= 0: 1.5 dx
        scalar radius_;

        //- Warned about a missing cloud
        bool warned_;

        //- Distances of the particles (work)
        DynamicList<scalar> dist_;


    // Private Member Functions

        //- Fill dist_ for the cloud; false if there is no such cloud
        bool distances();

        //- The largest distance of a fluid particle with minNeighbours;
        //  counts the particles beyond it
        scalar fluidFront(const sphCloud& fluid, label& nAhead) const;

        //- Column headers
        void writeFileHeader(Ostream& os);


public:

    //- Runtime type information
    TypeName("leadingEdge");


    // Constructors

        //- Construct from Time and dictionary
        leadingEdge
        (
            const word& name,
            const Time& runTime,
            const dictionary& dict
        );

        //- No copy construct
        leadingEdge(const leadingEdge&) = delete;

        //- No copy assignment
        void operator=(const leadingEdge&) = delete;


    //- Destructor
    virtual ~leadingEdge() = default;


    // Member Functions

        //- Read the settings
        virtual bool read(const dictionary& dict);

        //- Nothing to do
        virtual bool execute();

        //- Write one line
        virtual bool write();
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace functionObjects
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
