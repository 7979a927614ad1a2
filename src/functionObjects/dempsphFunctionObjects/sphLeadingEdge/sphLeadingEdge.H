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
    Foam::functionObjects::sphLeadingEdge

Group
    grpDempsphFunctionObjects

Description
    Logs the leading edge of an SPH fluid: the largest distance along a
    direction, from an origin, reached by a fluid particle of the liquid
    (plus an optional offset, e.g. half a particle spacing for the surface
    in front of the outermost particle centre).  For the dam break of
    Martin & Moyce (1952) this is the surge-front position x measured from
    the back wall.

    Which particles count as liquid (entries minNeighbours, radius): a
    particle counts if at least minNeighbours other fluid particles lie
    within radius of it.  The experimenter's front is the edge of the
    continuous liquid layer seen through the side wall, not a drop thrown
    ahead of it: an isolated particle (or a pair) ahead of the layer has
    fewer neighbours than any particle of a layer one particle thick
    (which has its neighbours across the depth and behind it), so it is
    left out.  minNeighbours 0 (the default) counts every particle, as
    before; the dam-break tutorial uses 3 within 1.5 dx (dx the initial
    spacing): the nearest particles of a lattice layer are dx apart.

    Mesh-less (timeFunctionObject + writeFile): the data go to
    postProcessing/<name>/<startTime>/sphLeadingEdge.dat with columns
    Time, front, nParticles (all fluid particles), nAhead (particles
    beyond the front that were left out as spray).

Usage
    In system/controlDict functions:
    \verbatim
    leadingEdge
    {
        type            sphLeadingEdge;
        libs            (dempsphFunctionObjects);
        cloud           fluid;          // optional, default fluid
        direction       (1 0 0);        // optional, normalised
        origin          (0 0 0);        // optional
        halfSpacing     yes;            // optional: add dx/2 of the fluid
        offset          0;              // optional extra offset
        minNeighbours   3;              // optional, default 0 (any particle)
        radius          0.03;           // optional, default 1.5 dx
        writeControl    timeStep;
        writeInterval   5;
    }
    \endverbatim

SourceFiles
    sphLeadingEdge.C

\*---------------------------------------------------------------------------*/

#ifndef functionObjects_sphLeadingEdge_H
#define functionObjects_sphLeadingEdge_H

#include "timeFunctionObject.H"
#include "writeFile.H"
#include "point.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace functionObjects
{

/*---------------------------------------------------------------------------*\
                       Class sphLeadingEdge Declaration
\*---------------------------------------------------------------------------*/

class sphLeadingEdge
:
    public timeFunctionObject,
    public writeFile
{
    // Private Data

        //- Name of the fluid cloud
        word cloudName_;

        //- Unit direction of the front
        vector direction_;

        //- Origin the front is measured from
        point origin_;

        //- Add half the fluid's initial spacing
        bool halfSpacing_;

        //- Extra offset
        scalar offset_;

        //- Fewest neighbours of a particle that counts (0: any)
        label minNeighbours_;

        //- Neighbour radius, <= 0: 1.5 dx of the fluid
        scalar radius_;


protected:

    // Protected Member Functions

        //- Column headers
        virtual void writeFileHeader(Ostream& os);


public:

    //- Runtime type information
    TypeName("sphLeadingEdge");


    // Constructors

        //- Construct from Time and dictionary
        sphLeadingEdge
        (
            const word& name,
            const Time& runTime,
            const dictionary& dict
        );

        //- No copy construct
        sphLeadingEdge(const sphLeadingEdge&) = delete;

        //- No copy assignment
        void operator=(const sphLeadingEdge&) = delete;


    //- Destructor
    virtual ~sphLeadingEdge() = default;


    // Member Functions

        //- Read the settings
        virtual bool read(const dictionary& dict);

        //- Nothing to do
        virtual bool execute();

        //- Write the front position
        virtual bool write();
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace functionObjects
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
