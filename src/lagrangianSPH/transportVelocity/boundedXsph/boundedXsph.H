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
    Foam::transportVelocities::boundedXsph

Description
    XSPH bounded by its weight: xsph_a = eps_XSPH/max(1, S_a) X_a.  In the
    bulk S_a < 1 (0.855 on a lattice at h = 1.3 dx) and this is the
    paper's XSPH; where particles crowd the drift stays the convex
    combination (1 - eps_XSPH) u_a + eps_XSPH u_mean, so a particle never
    stops moving with its own velocity (with the paper's form the drum's
    fluid runs away in the lifter pockets, where S_a reaches 3).

Usage
    \verbatim
    transportVelocity   boundedXsph;    // the default
    xsph                0.5;
    \endverbatim

SourceFiles
    boundedXsph.C

\*---------------------------------------------------------------------------*/

#ifndef transportVelocities_boundedXsph_H
#define transportVelocities_boundedXsph_H

#include "transportVelocity.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace transportVelocities
{

/*---------------------------------------------------------------------------*\
                    Class boundedXsph Declaration
\*---------------------------------------------------------------------------*/

class boundedXsph
:
    public transportVelocity
{
public:

    //- Runtime type information
    TypeName("boundedXsph");


    // Constructors

        //- Construct from constant/sphProperties
        explicit boundedXsph(const dictionary& sphDict);


    // Member Functions

        //- The correction from the XSPH sum X and its weight S
        virtual vector correction(const vector& X, const scalar S) const
        {
            return (coeff_/max(S, scalar(1)))*X;
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace transportVelocities
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
