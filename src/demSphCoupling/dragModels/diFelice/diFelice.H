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
    Foam::dragModels::diFelice

Description
    Drag law of Di Felice (1994) for a sphere in a suspension, the law of
    the DEM-SPH method of Markauskas et al.:

    \f[
        F_D = \frac{1}{8} C_d \rho_f \pi d^2 \varepsilon^{2 - \chi}
              |u_f - v| (u_f - v)
    \f]

    with
    \f[
        C_d = (0.63 + 4.8/\sqrt{Re})^2, \quad
        \chi = 3.7 - 0.65 \exp(-(1.5 - \log_{10} Re)^2/2),
        \quad Re = \varepsilon d |u_f - v|/\nu
    \f]

    Reference:
    \verbatim
        Di Felice, R. (1994).
        The voidage function for fluid-particle interaction systems.
        International Journal of Multiphase Flow, 20(1), 153-159.
    \endverbatim

    C_d |u_f - v| is evaluated as (0.63 sqrt|Ur| + 4.8 sqrt(nu/(eps d)))^2,
    which is the same number but finite at zero slip (K tends to the
    Stokes-like limit 2.88 pi mu d eps^(1 - 3.7)).  chi takes Re >= SMALL
    (chi -> 3.7 as Re -> 0).  No coefficients.

Usage
    \verbatim
        dragModel   diFelice;
    \endverbatim

SourceFiles
    diFelice.C

\*---------------------------------------------------------------------------*/

#ifndef dragModels_diFelice_H
#define dragModels_diFelice_H

#include "dragModel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace dragModels
{

/*---------------------------------------------------------------------------*\
                          Class diFelice Declaration
\*---------------------------------------------------------------------------*/

class diFelice
:
    public dragModel
{
public:

    //- Runtime type information
    TypeName("diFelice");


    // Constructors

        //- Construct from the coupling dictionary
        explicit diFelice(const dictionary& dict);


    //- Destructor
    virtual ~diFelice() = default;


    // Member Functions

        //- Drag coefficient C_d(Re)
        static scalar Cd(const scalar Re);

        //- Exponent chi(Re) of the voidage function
        static scalar chi(const scalar Re);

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
