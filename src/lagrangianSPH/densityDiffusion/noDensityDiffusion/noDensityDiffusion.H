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
    Foam::noDensityDiffusion

Description
    No density diffusion: the paper's continuity.

Usage
    \verbatim
    densityDiffusion { type none; }     // or no densityDiffusion entry
    \endverbatim

SourceFiles
    noDensityDiffusion.C

\*---------------------------------------------------------------------------*/

#ifndef noDensityDiffusion_H
#define noDensityDiffusion_H

#include "densityDiffusion.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                     Class noDensityDiffusion Declaration
\*---------------------------------------------------------------------------*/

class noDensityDiffusion
:
    public densityDiffusion
{
public:

    //- The pair term of the sweeps: none
    struct pairTerm
    {
        static constexpr bool active = false;
        static constexpr bool renormalised = false;

        static inline scalar departure
        (
            const scalar, const scalar, const scalar, const scalar,
            const scalar, const scalar, const scalar,
            const scalar, const scalar, const scalar
        )
        {
            return 0;
        }
    };


    //- Runtime type information
    TypeName("none");


    // Constructors

        //- Construct from constant/sphProperties and the coefficients
        noDensityDiffusion(const dictionary& sphDict, const dictionary&);
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
