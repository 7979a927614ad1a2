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
    Foam::contactPair

Description
    The geometry and kinematics of one contact, as seen from the particle
    the force acts on: the only input of the contact laws (normal,
    damping, tangential), so that each law can be tested on its own.

    For a particle-particle contact the normal points from the partner to
    this particle and the effective radius and mass are the reduced ones,
    R* = R1 R2/(R1 + R2), m* = m1 m2/(m1 + m2); for a wall contact they are
    the particle's own radius and mass.

SourceFiles
    contactPair.H

\*---------------------------------------------------------------------------*/

#ifndef contactPair_H
#define contactPair_H

#include "vector.H"
#include "scalar.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                         Struct contactPair Declaration
\*---------------------------------------------------------------------------*/

struct contactPair
{
    //- Overlap (> 0 in contact)
    scalar delta;

    //- Unit normal, from the partner (or wall) towards this particle
    vector normal;

    //- Velocity of this particle's contact point relative to the
    //  partner's, at the time of the force evaluation
    vector vRel;

    //- Relative displacement of the contact points over the step
    //  (mid-step relative velocity times deltaT): drives the tangential
    //  spring
    vector dsRel;

    //- Effective radius
    scalar Rstar;

    //- Effective mass
    scalar mstar;

    //- Effective Young's modulus of the pair
    scalar Estar;

    //- Effective shear modulus of the pair
    scalar Gstar;

    //- Damping coefficient of the pair (from its restitution)
    scalar alpha;

    //- Coulomb friction coefficient of the pair
    scalar mu;

    //- Angular velocity of this particle relative to the partner (or
    //  wall), at the time of the force evaluation
    vector omegaRel;

    //- Effective moment of inertia, I1 I2/(I1 + I2) (the particle's own
    //  against a wall)
    scalar Istar;

    //- Time step
    scalar deltaT;


    // Member Functions

        //- Normal relative velocity (< 0 approaching)
        inline scalar vn() const
        {
            return (vRel & normal);
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
