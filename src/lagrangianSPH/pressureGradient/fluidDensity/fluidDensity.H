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
    Foam::pressureGradients::fluidDensity

Description
    The pressure term of a fluid of its own density rho = rhoBar/eps over
    1/eps, and its adjoint continuity (model B: the fluid carries the
    whole pressure gradient, the grains feel F_D/eps - V rho_f g):
    \verbatim
        D u_a/Dt|p    = - 1/eps_a sum_b m_b/eps_b (p_a/rho_a^2 + p_b/rho_b^2)
                          grad_a W_ab
        D rhoBar_a/Dt = eps_a sum_b m_b/eps_b u_ab . grad_a W_ab
                        + rho_a (u_a + xsph_a) . grad eps_a
    \endverbatim
    with eps_a drifting with the particle, eps_a += grad eps_a . dr_a,
    between the coupling's updates, and rhoBar scaled with eps at them
    (holdFluidDensity): rho changes by the fluid's own compression only.
    The pair force is antisymmetric (momentum conserved exactly) and a
    mixture at rest keeps a residual of 0.05 g, as clear water does.  The
    paper's form (superficialDensity) gets -grad p/rhoBar as two large
    terms that cancel where eps varies, each with an O(1) kernel error
    there: a bed at rest is pushed by about 0.7 g on average.

Usage
    \verbatim
    pressureGradient    fluidDensity;   // constant/sphProperties (default)
    \endverbatim

SourceFiles
    fluidDensity.C

\*---------------------------------------------------------------------------*/

#ifndef pressureGradients_fluidDensity_H
#define pressureGradients_fluidDensity_H

#include "pressureGradient.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace pressureGradients
{

/*---------------------------------------------------------------------------*\
                        Class fluidDensity Declaration
\*---------------------------------------------------------------------------*/

class fluidDensity final
:
    public pressureGradientForm<fluidDensity>
{
public:

    //- Runtime type information
    TypeName("fluidDensity");


    // Constructors

        //- Construct from constant/sphProperties
        explicit fluidDensity(const dictionary&);


    // Member Functions

        //- 1/eps
        virtual scalar invEps(const scalar eps) const
        {
            return 1/eps;
        }

        //- p eps/rhoBar^2 = p/(eps rho^2)
        virtual scalar pressureTerm
        (
            const scalar p,
            const scalar rhoBar,
            const scalar eps
        ) const
        {
            return p*eps/(rhoBar*rhoBar);
        }

        //- eps sum + rho (drdt . grad eps)
        virtual scalar continuityRate
        (
            const scalar sum,
            const scalar eps,
            const scalar rhoBar,
            const vector& drdt,
            const vector* gradEps
        ) const
        {
            return
                gradEps
              ? eps*sum + (rhoBar/eps)*(drdt & *gradEps)
              : eps*sum;
        }

        //- Yes
        virtual bool holdsFluidDensity() const
        {
            return true;
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace pressureGradients
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
