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
    Foam::dragModels::stokes

Description
    Stokes drag with a power-law voidage correction, the creeping-flow
    limit of the other laws (C_d = 24/Re, Re = eps d |u_f - v|/nu):

    \f[
        F_D = 3 \pi \rho_f \nu d \, \varepsilon^{1 - n} (u_f - v)
    \f]

    The default n = 3.7 is the Re -> 0 limit of Di Felice's chi.  Valid
    for Re << 1 only; useful as a linear law for verification (the
    terminal velocity is explicit).

Usage
    \verbatim
        dragModel   stokes;
        stokesCoeffs
        {
            n       3.7;    // optional, voidage exponent
        }
    \endverbatim

SourceFiles
    stokes.C

\*---------------------------------------------------------------------------*/

#ifndef dragModels_stokes_H
#define dragModels_stokes_H

#include "dragModel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace dragModels
{

/*---------------------------------------------------------------------------*\
                           Class stokes Declaration
\*---------------------------------------------------------------------------*/

class stokes
:
    public dragModel
{
    // Private Data

        //- Voidage exponent n
        const scalar n_;


public:

    //- Runtime type information
    TypeName("stokes");


    // Constructors

        //- Construct from the coupling dictionary
        explicit stokes(const dictionary& dict);


    //- Destructor
    virtual ~stokes() = default;


    // Member Functions

        //- Drag coefficient K [kg/s] of F_D = K (u_f - v)
        virtual scalar K
        (
            const scalar d,
            const scalar eps,
            const scalar magUr,
            const scalar rhoF,
            const scalar nu
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace dragModels
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
