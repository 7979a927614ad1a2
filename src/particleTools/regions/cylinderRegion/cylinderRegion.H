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
    Foam::particleRegions::cylinderRegion

Description
    Solid circular cylinder between the centres of its two end faces.

Usage
    \verbatim
    charge
    {
        type    cylinder;
        point1  (0 0 -0.1);
        point2  (0 0 0.1);
        radius  0.05;
    }
    \endverbatim

SourceFiles
    cylinderRegion.C

\*---------------------------------------------------------------------------*/

#ifndef particleRegions_cylinderRegion_H
#define particleRegions_cylinderRegion_H

#include "particleRegion.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace particleRegions
{

/*---------------------------------------------------------------------------*\
                       Class cylinderRegion Declaration
\*---------------------------------------------------------------------------*/

class cylinderRegion
:
    public particleRegion
{
    // Private Data

        //- Centre of the first end face
        const point point1_;

        //- Centre of the second end face
        const point point2_;

        //- Radius
        const scalar radius_;

        //- point2 - point1
        const vector axis_;

        //- |axis|^2
        const scalar magSqrAxis_;


public:

    //- Runtime type information
    TypeName("cylinder");


    // Constructors

        //- Construct from dictionary
        cylinderRegion(const dictionary& dict, const Time& runTime);


    //- Destructor
    virtual ~cylinderRegion() = default;


    // Member Functions

        using particleRegion::inside;

        //- Is the point inside the cylinder (boundary included)?
        virtual bool inside(const point& p) const;

        //- Tight axis-aligned bounding box
        virtual boundBox bounds() const;

        //- pi r^2 L
        virtual scalar volume() const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace particleRegions
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
