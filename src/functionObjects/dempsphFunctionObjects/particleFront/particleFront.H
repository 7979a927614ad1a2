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
    Foam::functionObjects::particleFront

Group
    grpUtilitiesFunctionObjects

Description
    Position of the leading edge (front) of a particle cloud along a
    direction, for either cloud of dempsphFoam: the DEM grains (demCloud,
    the front of a grain is its centre plus its radius) or the SPH fluid
    (sphCloud, the centre plus half the initial spacing).  Written for the
    two-phase dam break, where the fronts of the water and of the glass
    beads are compared (Sun et al. 2013; Markauskas et al.).

    front = max over the particles of (x - origin) & direction + offset,
    or, with a quantile q < 1, the q-quantile of that distance over the
    cloud, so that a few particles thrown ahead (splash, a bouncing bead)
    do not define the front.  Both are written, with the particle count.

    Output: postProcessing/<name>/<startTime>/particleFront.dat with
    columns Time, front, front_q, nParticles.  Nothing is written while the
    cloud is empty.

Usage
    system/controlDict:
    \verbatim
    functions
    {
        grainsFront
        {
            type            particleFront;
            libs            (dempsphFunctionObjects);
            cloud           grains;         // or fluid
            direction       (1 0 0);
            origin          (0 0 0);
            quantile        0.995;          // optional, default 1 (max)
            writeControl    timeStep;
            writeInterval   10;
        }
    }
    \endverbatim

SourceFiles
    particleFront.C

\*---------------------------------------------------------------------------*/

#ifndef functionObjects_particleFront_H
#define functionObjects_particleFront_H

#include "timeFunctionObject.H"
#include "writeFile.H"
#include "point.H"
#include "DynamicList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace functionObjects
{

/*---------------------------------------------------------------------------*\
                        Class particleFront Declaration
\*---------------------------------------------------------------------------*/

class particleFront
:
    public timeFunctionObject,
    public writeFile
{
    // Private Data

        //- Name of the cloud
        word cloudName_;

        //- Unit direction of propagation
        vector direction_;

        //- Origin of the distance
        point origin_;

        //- Quantile of the distance (1: the maximum)
        scalar quantile_;

        //- Work list of the distances
        DynamicList<scalar> dist_;


    // Private Member Functions

        //- Fill dist_ for the cloud; false if the cloud does not exist
        bool distances();


public:

    //- Runtime type information
    TypeName("particleFront");


    // Constructors

        //- Construct from Time and dictionary
        particleFront
        (
            const word& name,
            const Time& runTime,
            const dictionary& dict
        );

        //- No copy construct
        particleFront(const particleFront&) = delete;

        //- No copy assignment
        void operator=(const particleFront&) = delete;


    //- Destructor
    virtual ~particleFront() = default;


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
