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
    Foam::demInjectionModels::randomInRegion

Description
    Random sequential addition of grains in a region: generates grains in a region of space (particleRegion: box, cylinder,
    closed STL volume) at a given mass rate or in chunks at given times,
    with diameters uniform in [dMin, dMax], a species mix by volume
    fraction, no overlap with the grains present, the grains just made
    or the walls, reproducible from a seed (OpenFOAM's Random, reseeded at
    every injection event from the seed and the event count, so that a
    restart continues the same sequence).

    The species of each new grain is the one furthest below its volume
    fraction of the volume injected so far, so the mix follows the
    fractions exactly, not only on average.

Usage
    \verbatim
    injection
    {
        pour
        {
            type        randomInRegion;     // optional, the default
            region      { type box; min (0 0 0.1); max (0.1 0.1 0.2); }
            composition { glass 1; }        // volume fractions
            dMin        2.7e-3;
            dMax        2.7e-3;
            U           (0 0 -0.5);         // optional, default 0
            seed        1;                  // optional, default 1

            massRate    0.2;                // kg/s, from start to end
            start       0;
            end         1;
            // or, instead of massRate/start/end:
            // chunks   ((0 0.1) (0.5 0.1));   // (time mass)

            maxAttempts 1000;               // optional: tries per grain
        }
    }
    \endverbatim

SourceFiles
    randomInRegion.C

\*---------------------------------------------------------------------------*/

#ifndef randomInRegion_H
#define randomInRegion_H

#include "demInjectionModel.H"
#include "particleRegion.H"
#include "Tuple2.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace demInjectionModels
{

/*---------------------------------------------------------------------------*\
                       Class randomInRegion Declaration
\*---------------------------------------------------------------------------*/

class randomInRegion
:
    public demInjectionModel
{
    // Private Data

        //- Volume to fill
        autoPtr<particleRegion> region_;

        //- Material (species) index of each composition entry
        labelList species_;

        //- Volume fraction of each entry (sums to 1)
        scalarList fraction_;

        //- Density of each entry
        scalarList rho_;

        //- Diameter range
        scalar dMin_;
        scalar dMax_;

        //- Initial velocity
        vector U0_;

        //- Chunks (time mass) instead of a rate
        List<Tuple2<scalar, scalar>> chunks_;

        //- Mass rate and its time interval
        scalar massRate_;
        scalar start_;
        scalar end_;

        //- Random seed
        label seed_;

        //- Position trials per grain
        label maxAttempts_;


        // State (restart)

            //- Mass injected so far
            scalar injectedMass_;

            //- Volume injected so far per composition entry
            scalarList injectedVolume_;

            //- Injection events so far (reseeds the generator)
            label nEvents_;

            //- Warned about a full region
            bool warned_;


public:

    //- Runtime type information
    TypeName("randomInRegion");


    // Constructors

        //- Construct from the injector's dictionary
        randomInRegion
        (
            const word& name,
            const dictionary& dict,
            const Time& runTime,
            const UList<demMaterial>& materials
        );


    //- Destructor
    virtual ~randomInRegion() = default;


    // Member Functions

        //- Smallest and largest diameter
        virtual scalar dMin() const
        {
            return dMin_;
        }
        virtual scalar dMax() const
        {
            return dMax_;
        }

        //- Species (material indices) injected
        virtual const labelList& species() const
        {
            return species_;
        }

        //- Bounds of the region
        virtual boundBox bounds() const
        {
            return region_->bounds();
        }

        //- Initial velocity of new grains
        virtual const vector& U0() const
        {
            return U0_;
        }

        //- Mass that should have been injected by time t
        virtual scalar massDue(const scalar t) const;

        //- Mass injected so far
        virtual scalar injectedMass() const
        {
            return injectedMass_;
        }

        //- Append the grains due by the current time to newX, newD and
        //  newSpecies, away from the grains (x, d) and the walls
        virtual void inject
        (
            const UList<point>& x,
            const UList<scalar>& d,
            const wallList& walls,
            DynamicList<point>& newX,
            DynamicList<scalar>& newD,
            DynamicList<label>& newSpecies
        );


    // Restart

        //- Write the state into a dictionary
        virtual void writeState(dictionary& dict) const;

        //- Read the state from a dictionary (if present)
        virtual void readState(const dictionary& dict);
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace demInjectionModels
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
