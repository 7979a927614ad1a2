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
    Foam::taitEquationOfState

Description
    Tait equation of state for the superficial density (the paper's
    Eq. state):
    \verbatim
        p = rho0 c^2/gamma [ (rhoBar/(eps rho0))^gamma - 1 ]
    \endverbatim
    with rhoBar = eps rho_f the superficial density and eps the fluid
    fraction (1 without grains).  gamma = 1 by default, as the paper
    (after Morris et al. 1997 and Gao & Herbst 2009); 7 is the usual
    choice of free-surface SPH.  The speed of sound is given (c) or
    derived from the expected largest velocity, c = 10 maxVelocity, which
    keeps density variations near 1 %.

Usage
    In constant/sphProperties:
    \verbatim
    rho0        1000;
    gamma       1;          // optional, default 1
    c           40;         // or:
    maxVelocity 4;          // c = 10 maxVelocity
    \endverbatim

SourceFiles
    taitEquationOfState.C

\*---------------------------------------------------------------------------*/

#ifndef taitEquationOfState_H
#define taitEquationOfState_H

#include "dictionary.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                     Class taitEquationOfState Declaration
\*---------------------------------------------------------------------------*/

class taitEquationOfState
{
    // Private Data

        //- Reference density
        scalar rho0_;

        //- Exponent
        scalar gamma_;

        //- Speed of sound
        scalar c_;

        //- Expected largest velocity (c/10 when c is given)
        scalar maxVelocity_;

        //- rho0 c^2/gamma
        scalar B_;


public:

    // Constructors

        //- Construct from the fluid dictionary
        explicit taitEquationOfState(const dictionary& dict);


    // Member Functions

        //- Reference density
        scalar rho0() const
        {
            return rho0_;
        }

        //- Exponent
        scalar gamma() const
        {
            return gamma_;
        }

        //- Speed of sound
        scalar c() const
        {
            return c_;
        }

        //- Expected largest velocity
        scalar maxVelocity() const
        {
            return maxVelocity_;
        }

        //- Pressure of superficial density rhoBar at fluid fraction eps
        inline scalar p(const scalar rhoBar, const scalar eps) const
        {
            const scalar ratio = rhoBar/(eps*rho0_);
            return
                gamma_ == 1
              ? B_*(ratio - 1)
              : B_*(std::pow(ratio, gamma_) - 1);
        }

        //- Superficial density of pressure p at fluid fraction eps
        inline scalar rho(const scalar p, const scalar eps) const
        {
            return
                eps*rho0_
               *(
                    gamma_ == 1
                  ? 1 + p/B_
                  : std::pow(1 + p/B_, 1/gamma_)
                );
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
