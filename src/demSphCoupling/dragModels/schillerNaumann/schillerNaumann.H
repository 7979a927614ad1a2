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
    Foam::dragModels::schillerNaumann

Description
    Single-sphere drag of Schiller & Naumann (1933) with a power-law
    voidage correction (Wen & Yu 1966 for the default n = 3.65):

    \f[
        F_D = \frac{1}{8} C_d \rho_f \pi d^2 \varepsilon^{2 - n}
              |u_f - v| (u_f - v)
    \f]

    with
    \f[
        C_d = \frac{24}{Re}(1 + 0.15 Re^{0.687}) \; (Re \le 1000), \quad
        C_d = 0.44 \; (Re > 1000), \quad Re = \varepsilon d |u_f - v|/\nu
    \f]

    It has the structure of Di Felice's law with a constant exponent, for
    comparison.  With n = 3.65 it is the Wen & Yu drag as used in
    Gidaspow's model (beta = 3/4 C_d eps (1 - eps) rho |Ur| eps^-2.65 / d).

Usage
    \verbatim
        dragModel   schillerNaumann;
        schillerNaumannCoeffs
        {
            n       3.65;   // optional, voidage exponent
        }
    \endverbatim

SourceFiles
    schillerNaumann.C

\*---------------------------------------------------------------------------*/

#ifndef dragModels_schillerNaumann_H
#define dragModels_schillerNaumann_H

#include "dragModel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace dragModels
{

/*---------------------------------------------------------------------------*\
                       Class schillerNaumann Declaration
\*---------------------------------------------------------------------------*/

class schillerNaumann
:
    public dragModel
{
    // Private Data

        //- Voidage exponent n
        const scalar n_;


public:

    //- Runtime type information
    TypeName("schillerNaumann");


    // Constructors

        //- Construct from the coupling dictionary
        explicit schillerNaumann(const dictionary& dict);


    //- Destructor
    virtual ~schillerNaumann() = default;


    // Member Functions

        //- Drag coefficient C_d(Re)
        static scalar Cd(const scalar Re);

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
