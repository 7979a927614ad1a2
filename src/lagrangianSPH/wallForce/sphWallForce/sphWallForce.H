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
    Foam::sphWallForce

Description
    Abstract base of the repulsive wall forces on SPH fluid particles,
    selected at run time by the 'type' entry of the 'wallForce'
    sub-dictionary of constant/sphProperties (default monaghan, the
    paper's force).  Every model is a force per unit mass along the wall
    normal that depends on the distance r to the wall only, never on the
    fluid pressure: no tension can pull a particle onto a wall (the
    paper's reason for the repulsive boundary).

    The base class also combines the contacts of one particle with
    several triangles (entry 'corners'):
    - sum: every contact acts in full.  Right where walls meet at 90
      degrees or more (box corners), but a particle inside a concave
      fold of a faceted curved wall (a drum shell made of triangles) sees
      both facets: the force doubles in a thin wedge by the fold and
      drops to the single-facet value as the particle leaves it, a kick.
    - angleWeighted: contacts are taken nearest first; a further contact
      acts with the weight 1 - cos^2(angle to the normal of the nearest
      contact already taken) when that angle is below 90 degrees, in full
      otherwise.  Perpendicular walls still add up, the facets of a
      smooth wall act as one surface.

Usage
    In constant/sphProperties:
    \verbatim
    wallForce
    {
        type        monaghan;   // optional, default monaghan
        corners     sum;        // optional: sum (default), angleWeighted
        // the model's coefficients, inline or in <type>Coeffs
    }
    \endverbatim

SourceFiles
    sphWallForce.C
    sphWallForceNew.C

\*---------------------------------------------------------------------------*/

#ifndef sphWallForce_H
#define sphWallForce_H

#include "dictionary.H"
#include "vector.H"
#include "autoPtr.H"
#include "Enum.H"
#include "UList.H"
#include "wallContact.H"
#include "runTimeSelectionTables.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                        Class sphWallForce Declaration
\*---------------------------------------------------------------------------*/

class sphWallForce
{
public:

    // Public Data Types

        //- How the contacts of one particle are combined
        enum cornerModel
        {
            SUM,
            ANGLE_WEIGHTED
        };

        //- Names of the corner models
        static const Enum<cornerModel> cornerModelNames;


protected:

    // Protected Data

        //- Coefficients (<type>Coeffs or the dictionary itself)
        const dictionary coeffs_;

        //- Contact combination
        cornerModel corners_;


public:

    //- Runtime type information
    TypeName("sphWallForce");


    // Declare run-time constructor selection table

        declareRunTimeSelectionTable
        (
            autoPtr,
            sphWallForce,
            dictionary,
            (
                const dictionary& dict,
                const scalar dx,
                const scalar h,
                const scalar defaultD
            ),
            (dict, dx, h, defaultD)
        );


    // Constructors

        //- Construct from the 'wallForce' sub-dictionary (may be empty),
        //  the fluid's initial spacing and smoothing length and the
        //  default strength (maxVelocity^2)
        sphWallForce
        (
            const dictionary& dict,
            const scalar dx,
            const scalar h,
            const scalar defaultD
        );

        //- No copy construct
        sphWallForce(const sphWallForce&) = delete;

        //- No copy assignment
        void operator=(const sphWallForce&) = delete;


    // Selectors

        //- Select from the dictionary's optional 'type' entry
        static autoPtr<sphWallForce> New
        (
            const dictionary& dict,
            const scalar dx,
            const scalar h,
            const scalar defaultD
        );


    //- Destructor
    virtual ~sphWallForce() = default;


    // Member Functions

        //- Range: no force at or beyond this distance
        virtual scalar range() const = 0;

        //- Magnitude of the force per unit mass at distance r (along n)
        virtual scalar f(const scalar r) const = 0;

        //- Stiffness -df/dr at distance r (>= 0, 0 at and beyond the
        //  range), by central difference of f so that every model has
        //  one: the time-step bound of a wall contact (sphCloud)
        scalar stiffness(const scalar r) const;

        //- Contact combination
        cornerModel corners() const
        {
            return corners_;
        }

        //- Force per unit mass of the contacts of one particle
        vector force(const UList<wallContact>& contacts) const;

        //- One-line description for the log
        virtual void writeInfo(Ostream& os) const = 0;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
