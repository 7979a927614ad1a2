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
    Foam::particleRegions::boxRegion

Description
    Axis-aligned box region.

Usage
    \verbatim
    column
    {
        type    box;
        min     (0 0 0);
        max     (0.2 0.3 0.4);
    }
    \endverbatim

SourceFiles
    boxRegion.C

\*---------------------------------------------------------------------------*/

#ifndef particleRegions_boxRegion_H
#define particleRegions_boxRegion_H

#include "particleRegion.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace particleRegions
{

/*---------------------------------------------------------------------------*\
                          Class boxRegion Declaration
\*---------------------------------------------------------------------------*/

class boxRegion
:
    public particleRegion
{
    // Private Data

        //- The box
        boundBox box_;


public:

    //- Runtime type information
    TypeName("box");


    // Constructors

        //- Construct from dictionary
        boxRegion(const dictionary& dict, const Time& runTime);


    //- Destructor
    virtual ~boxRegion() = default;


    // Member Functions

        using particleRegion::inside;

        //- Is the point inside the box (boundary included)?
        virtual bool inside(const point& p) const;

        //- The box
        virtual boundBox bounds() const;

        //- Volume of the box
        virtual scalar volume() const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace particleRegions
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
