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
    Foam::particleRegion

Description
    A closed volume of space to be filled with particles, selected at run
    time from a dictionary, the way blockMesh/setFields describe volumes
    for meshes:

    \verbatim
    column
    {
        type    box;          // box | cylinder | triSurface
        min     (0 0 0);
        max     (0.2 0.3 0.4);
    }
    \endverbatim

    lattice(dx) gives the centres of a simple cubic lattice of spacing dx
    inside the volume: the cells of the lattice start at the lower corner
    of bounds(), so a box holds exactly (max - min)/dx cells per direction
    and every particle stands for a cube dx^3 of the volume.

SourceFiles
    particleRegion.C
    particleRegionNew.C

\*---------------------------------------------------------------------------*/

#ifndef particleRegion_H
#define particleRegion_H

#include "Time.H"
#include "dictionary.H"
#include "pointField.H"
#include "boolList.H"
#include "boundBox.H"
#include "runTimeSelectionTables.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                       Class particleRegion Declaration
\*---------------------------------------------------------------------------*/

class particleRegion
{
protected:

    // Protected Data

        //- Time (for the case folders)
        const Time& time_;

        //- Region name (the dictionary's keyword)
        const word name_;


public:

    //- Runtime type information
    TypeName("particleRegion");


    // Declare run-time constructor selection table

        declareRunTimeSelectionTable
        (
            autoPtr,
            particleRegion,
            dictionary,
            (const dictionary& dict, const Time& runTime),
            (dict, runTime)
        );


    // Constructors

        //- Construct from dictionary
        particleRegion(const dictionary& dict, const Time& runTime);

        //- No copy construct
        particleRegion(const particleRegion&) = delete;

        //- No copy assignment
        void operator=(const particleRegion&) = delete;


    // Selectors

        //- Select from the dictionary's 'type' entry
        static autoPtr<particleRegion> New
        (
            const dictionary& dict,
            const Time& runTime
        );


    //- Destructor
    virtual ~particleRegion() = default;


    // Member Functions

        //- Region name (the dictionary's keyword)
        const word& name() const
        {
            return name_;
        }

        //- Is the point inside the volume?
        virtual bool inside(const point& p) const = 0;

        //- Inside test of many points at once (overridden where a batch
        //  query is cheaper than single ones)
        virtual boolList inside(const pointField& points) const;

        //- Bounding box of the volume
        virtual boundBox bounds() const = 0;

        //- Volume enclosed
        virtual scalar volume() const = 0;

        //- Estimated number of lattice points at spacing dx, without
        //  building the lattice: volume()/dx^3, at most the lattice cells
        //  of bounds()
        scalar latticeEstimate(const scalar dx) const;

        //- Centres of a simple cubic lattice of spacing dx inside the
        //  volume, ordered x fastest, then y, then z
        pointField lattice(const scalar dx) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
