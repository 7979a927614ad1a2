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
    Foam::wallForces::monaghan

Description
    Repulsive boundary force of Monaghan (1994) between a fluid particle
    and a wall, per unit mass of the particle (the paper's force, the
    default of sphWallForce):
    \verbatim
        f = D [ (r0/r)^p1 - (r0/r)^p2 ] n / r     r < r0,  0 beyond
    \endverbatim
    r the distance to the closest point of the wall, n the unit normal
    from the wall to the particle.  The force does not depend on the
    fluid pressure, so no artificial tension pulls particles onto walls
    (the paper's reason for it).

    r0 is Monaghan's initial spacing between the fluid and the wall.  A
    fluid filled on a lattice of spacing dx up to a wall starts dx/2 from
    it, so r0 defaults to dx/2: the initial state is then free of wall
    forces (r0 = dx would blow the first layer off the walls).  D is of
    the order of the largest velocity squared (Monaghan: 5 g H for a
    column of height H); default maxVelocity^2.

    References:
    \verbatim
        Monaghan, J.J. (1994). Simulating free surface flows with SPH.
        J. Comput. Phys. 110, 399-406.
    \endverbatim

Usage
    In constant/sphProperties:
    \verbatim
    wallForce
    {
        type    monaghan;   // optional (default)
        D       19.6;       // optional, default maxVelocity^2
        r0      0.01;       // optional, default dx/2 (initial wall distance)
        p1      12;         // optional
        p2      4;          // optional
        corners sum;        // optional, see sphWallForce
    }
    \endverbatim

SourceFiles
    monaghanWallForce.C

\*---------------------------------------------------------------------------*/

#ifndef monaghanWallForce_H
#define monaghanWallForce_H

#include "sphWallForce.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace wallForces
{

/*---------------------------------------------------------------------------*\
                          Class monaghan Declaration
\*---------------------------------------------------------------------------*/

class monaghan final
:
    public sphWallForce
{
    // Private Data

        //- Strength, of the order of the largest velocity squared
        scalar D_;

        //- Range (initial particle spacing)
        scalar r0_;

        //- Exponents
        scalar p1_;
        scalar p2_;


public:

    //- Runtime type information
    TypeName("monaghan");


    // Constructors

        //- Construct from the 'wallForce' sub-dictionary (may be empty)
        monaghan
        (
            const dictionary& dict,
            const scalar dx,
            const scalar h,
            const scalar defaultD
        );


    //- Destructor
    virtual ~monaghan() = default;


    // Member Functions

        //- Range
        virtual scalar range() const
        {
            return r0_;
        }

        //- Strength
        scalar D() const
        {
            return D_;
        }

        //- Magnitude of the force per unit mass at distance r (along n)
        virtual scalar f(const scalar r) const
        {
            if (r >= r0_)
            {
                return 0;
            }
            const scalar x = r0_/max(r, 1e-3*r0_);
            return D_*(std::pow(x, p1_) - std::pow(x, p2_))/max(r, 1e-3*r0_);
        }

        //- One-line description for the log
        virtual void writeInfo(Ostream& os) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace wallForces
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
