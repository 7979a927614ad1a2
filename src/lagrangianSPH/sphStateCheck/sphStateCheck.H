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
    Foam::sphStateCheck

Description
    The check of the fluid's state that stops a run going bad: a particle
    whose position, velocity, density or interaction force is not finite,
    whose fluid fraction is outside (0, 1], or whose density ratio
    rho/(eps rho0) is outside densityRange.  Checked at the start of a
    step (the state the coupling handed over) and after the density sweep
    and the force sweep of a step (the state the step would give); the
    first such particle, in storage order, is returned, one whose own
    state went bad before the neighbours it contaminated through the pair
    sums.

Usage
    In constant/sphProperties:
    \verbatim
    densityRange    (0.5 2);        // optional: rho/(eps rho0) allowed
    \endverbatim

SourceFiles
    sphStateCheck.C

\*---------------------------------------------------------------------------*/

#ifndef sphStateCheck_H
#define sphStateCheck_H

#include "dictionary.H"
#include "pointField.H"
#include "vectorField.H"
#include "scalarField.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                       Class sphStateCheck Declaration
\*---------------------------------------------------------------------------*/

class sphStateCheck
{
    // Private Data

        //- Allowed range of rho/(eps rho0)
        scalar min_;
        scalar max_;


public:

    // Constructors

        //- Construct from constant/sphProperties
        explicit sphStateCheck(const dictionary& sphDict);


    // Member Functions

        //- Lower end of the density ratio allowed
        scalar min() const
        {
            return min_;
        }

        //- Upper end of the density ratio allowed
        scalar max() const
        {
            return max_;
        }

        //- The first particle with a bad state at the start of a step,
        //  -1 if none
        label firstBadAtStart
        (
            const UList<point>& x,
            const UList<vector>& U,
            const UList<scalar>& rhoBar,
            const UList<scalar>& eps,
            const UList<vector>& fInt,
            const scalar rho0,
            const bool parallel
        ) const;

        //- The first particle with a bad state after a step: its new
        //  density, the velocity U + dtHalf a of the new acceleration
        //  (ax, ay, az) and the new XSPH correction; -1 if none
        label firstBadAfterStep
        (
            const UList<point>& x,
            const UList<vector>& U,
            const UList<scalar>& rhoBar,
            const UList<scalar>& eps,
            const scalar* ax,
            const scalar* ay,
            const scalar* az,
            const UList<vector>& xsph,
            const scalar dtHalf,
            const scalar rho0,
            const bool parallel
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
