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
    Foam::sphTimeStepControl

Description
    The largest stable time step of the fluid (Monaghan 1992; Morris et
    al. 1997):
    \verbatim
        dt = min( CFL h/(c + |u|_max),
                  force sqrt(h/|a|_max),
                  viscous h^2/nu,
                  dt_wall )
    \endverbatim
    dt_wall the bound of the stiffest wall contact (sphWallModel).

Usage
    In constant/sphProperties (optional, defaults shown):
    \verbatim
    timeStep { CFL 0.2; viscous 0.125; force 0.25; wall 0.5; }
    \endverbatim
    (wall is read by sphWallModel.)

SourceFiles
    sphTimeStepControl.C

\*---------------------------------------------------------------------------*/

#ifndef sphTimeStepControl_H
#define sphTimeStepControl_H

#include "dictionary.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                     Class sphTimeStepControl Declaration
\*---------------------------------------------------------------------------*/

class sphTimeStepControl
{
    // Private Data

        //- Acoustic CFL, viscous and force coefficients
        scalar cfl_;
        scalar viscous_;
        scalar force_;


public:

    // Constructors

        //- Construct from constant/sphProperties
        explicit sphTimeStepControl(const dictionary& sphDict);


    // Member Functions

        //- The stable step for smoothing length h, sound speed c,
        //  viscosity nu, the largest |u|^2 and |a|^2, and the walls' bound
        scalar maxDeltaT
        (
            const scalar h,
            const scalar c,
            const scalar nu,
            const scalar u2Max,
            const scalar a2Max,
            const scalar wallDeltaT
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
