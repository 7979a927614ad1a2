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
    Foam::pressureGradients::superficialDensity

Description
    The paper's pressure term and continuity, in the superficial density
    rhoBar = eps rho (Markauskas et al., "Governing equations of the
    fluid phase"):
    \verbatim
        D u_a/Dt|p    = - sum_b m_b (p_a/rhoBar_a^2 + p_b/rhoBar_b^2)
                          grad_a W_ab
        D rhoBar_a/Dt = sum_b m_b u_ab . grad_a W_ab
    \endverbatim
    Where the fluid fraction varies within a kernel it pushes the pore
    fluid (see fluidDensity); identical to fluidDensity in clear water.

Usage
    \verbatim
    pressureGradient    superficialDensity;     // constant/sphProperties
    \endverbatim

SourceFiles
    superficialDensity.C

\*---------------------------------------------------------------------------*/

#ifndef pressureGradients_superficialDensity_H
#define pressureGradients_superficialDensity_H

#include "pressureGradient.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace pressureGradients
{

/*---------------------------------------------------------------------------*\
                     Class superficialDensity Declaration
\*---------------------------------------------------------------------------*/

class superficialDensity final
:
    public pressureGradientForm<superficialDensity>
{
public:

    //- Runtime type information
    TypeName("superficialDensity");


    // Constructors

        //- Construct from constant/sphProperties
        explicit superficialDensity(const dictionary&);


    // Member Functions

        //- 1
        virtual scalar invEps(const scalar) const
        {
            return 1;
        }

        //- p/rhoBar^2
        virtual scalar pressureTerm
        (
            const scalar p,
            const scalar rhoBar,
            const scalar
        ) const
        {
            return p/(rhoBar*rhoBar);
        }

        //- The sum itself
        virtual scalar continuityRate
        (
            const scalar sum,
            const scalar,
            const scalar,
            const vector&,
            const vector*
        ) const
        {
            return sum;
        }

        //- No: rhoBar follows the continuity alone
        virtual bool holdsFluidDensity() const
        {
            return false;
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace pressureGradients
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
