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
    Foam::demInjectionModel

Description
    Base class of the ways grains are fed into the cloud: each injector of
    the 'injection' dictionary of constant/demProperties is one model,
    selected by its 'type' entry.  A model places the grains due by the
    current time away from the grains present and the walls, and keeps
    the mass it has injected so far (its restart state, in
    <time>/grains/cloudProperties).

    Models:
      - randomInRegion (the default): random non-overlapping placement in
        a region at a mass rate or in chunks.

Usage
    \verbatim
    injection
    {
        <name>
        {
            type        randomInRegion;     // optional, the default
            ...                             // the model's entries
        }
    }
    \endverbatim

SourceFiles
    demInjectionModel.C
    demInjectionModelNew.C

\*---------------------------------------------------------------------------*/

#ifndef demInjectionModel_H
#define demInjectionModel_H

#include "demMaterial.H"
#include "wallList.H"
#include "boundBox.H"
#include "DynamicList.H"
#include "runTimeSelectionTables.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                      Class demInjectionModel Declaration
\*---------------------------------------------------------------------------*/

class demInjectionModel
{
protected:

    // Protected Data

        //- Injector name
        const word name_;

        //- Time
        const Time& time_;


public:

    //- Runtime type information
    TypeName("demInjectionModel");


    // Declare run-time constructor selection table

        declareRunTimeSelectionTable
        (
            autoPtr,
            demInjectionModel,
            dictionary,
            (
                const word& name,
                const dictionary& dict,
                const Time& runTime,
                const UList<demMaterial>& materials
            ),
            (name, dict, runTime, materials)
        );


    // Constructors

        //- Construct from the injector's name and Time
        demInjectionModel(const word& name, const Time& runTime);

        //- No copy construct
        demInjectionModel(const demInjectionModel&) = delete;

        //- No copy assignment
        void operator=(const demInjectionModel&) = delete;


    // Selectors

        //- Select by the injector dictionary's 'type' (default
        //  randomInRegion)
        static autoPtr<demInjectionModel> New
        (
            const word& name,
            const dictionary& dict,
            const Time& runTime,
            const UList<demMaterial>& materials
        );


    //- Destructor
    virtual ~demInjectionModel() = default;


    // Member Functions

        //- Injector name
        const word& name() const
        {
            return name_;
        }

        //- Smallest and largest diameter injected
        virtual scalar dMin() const = 0;
        virtual scalar dMax() const = 0;

        //- Species (material indices) injected
        virtual const labelList& species() const = 0;

        //- Bounds of the region grains are placed in
        virtual boundBox bounds() const = 0;

        //- Initial velocity of new grains
        virtual const vector& U0() const = 0;

        //- Mass that should have been injected by time t
        virtual scalar massDue(const scalar t) const = 0;

        //- Mass injected so far
        virtual scalar injectedMass() const = 0;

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
        ) = 0;


    // Restart

        //- Write the state into a dictionary
        virtual void writeState(dictionary& dict) const = 0;

        //- Read the state from a dictionary (if present)
        virtual void readState(const dictionary& dict) = 0;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
