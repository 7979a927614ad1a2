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
    Foam::molteniColagrossi

Description
    Molteni & Colagrossi's (2009) density diffusion, optionally with the
    hydrostatic correction of Fourtakas et al. (2019):
    \verbatim
        psi_ab = rho_a - rho_b - rho0 g . r_ab/c^2
    \endverbatim
    (the last term only with hydrostaticCorrection: without it the
    diffusion drives a column at rest towards uniform density).  Not
    consistent where the kernel is cut (free surface, repulsive walls):
    a density gradient normal to the cut gives a net flux of density into
    the surface layer.

Usage
    \verbatim
    densityDiffusion
    {
        type                    molteniColagrossi;
        delta                   0.1;    // optional, > 0
        hydrostaticCorrection   true;   // optional
    }
    \endverbatim

SourceFiles
    molteniColagrossi.C

\*---------------------------------------------------------------------------*/

#ifndef molteniColagrossi_H
#define molteniColagrossi_H

#include "densityDiffusion.H"
#include "Switch.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                      Class molteniColagrossi Declaration
\*---------------------------------------------------------------------------*/

class molteniColagrossi
:
    public densityDiffusion
{
    // Private Data

        //- Take the hydrostatic density difference out
        Switch hydrostatic_;


public:

    //- The pair term of the sweeps: rho_ab less the linear field (h)
    struct pairTerm
    {
        static constexpr bool active = true;
        static constexpr bool renormalised = false;

        static inline scalar departure
        (
            const scalar rhoab,
            const scalar dx, const scalar dy, const scalar dz,
            const scalar hx, const scalar hy, const scalar hz,
            const scalar, const scalar, const scalar
        )
        {
            return rhoab - (hx*dx + hy*dy + hz*dz);
        }
    };


    //- Runtime type information
    TypeName("molteniColagrossi");


    // Constructors

        //- Construct from constant/sphProperties and the coefficients
        molteniColagrossi
        (
            const dictionary& sphDict,
            const dictionary& coeffs
        );


    // Member Functions

        //- rho0 g/c^2 with the hydrostatic correction, else zero
        virtual vector linearField
        (
            const scalar rho0,
            const vector& g,
            const scalar c
        ) const;

        //- Write the model and its settings
        virtual void writeInfo(Ostream& os) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
