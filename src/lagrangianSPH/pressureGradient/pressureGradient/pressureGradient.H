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
    Foam::pressureGradient

Description
    Abstract base of the forms of the fluid's pressure term and its
    adjoint continuity in a mixture with grains (fluid fraction eps, the
    superficial density rhoBar = eps rho), selected by the word
    'pressureGradient' of constant/sphProperties (default fluidDensity).
    Both forms are -grad p/rhoBar in the continuum and identical where
    eps = 1.  The pair sweeps take per particle the pressure factor P and
    the factor iE (invEps) of the symmetric pair term (sphPairTerms):
    \verbatim
        a_a|p = sum_b m_b (-(P_a iE_b + P_b iE_a) F_ab) r_ab
    \endverbatim
    and the form turns the continuity sum of a particle into its rate
    (continuityRate).  Virtual functions are called per particle, outside
    the pair loops.

SourceFiles
    pressureGradient.C
    pressureGradientNew.C

\*---------------------------------------------------------------------------*/

#ifndef pressureGradient_H
#define pressureGradient_H

#include "dictionary.H"
#include "vector.H"
#include "autoPtr.H"
#include "runTimeSelectionTables.H"
#include "taitEquationOfState.H"
#include "UList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                      Class pressureGradient Declaration
\*---------------------------------------------------------------------------*/

class pressureGradient
{
public:

    //- Runtime type information
    TypeName("pressureGradient");


    // Declare run-time constructor selection table

        declareRunTimeSelectionTable
        (
            autoPtr,
            pressureGradient,
            dictionary,
            (const dictionary& sphDict),
            (sphDict)
        );


    // Constructors

        //- Construct null
        pressureGradient() = default;


    // Selectors

        //- Select by the word 'pressureGradient' of sphDict
        static autoPtr<pressureGradient> New(const dictionary& sphDict);


    //- Destructor
    virtual ~pressureGradient() = default;


    // Member Functions

        //- The factor iE of a particle's pair terms
        virtual scalar invEps(const scalar eps) const = 0;

        //- The pressure factor P of a particle of pressure p
        virtual scalar pressureTerm
        (
            const scalar p,
            const scalar rhoBar,
            const scalar eps
        ) const = 0;

        //- The rate D rhoBar/Dt of a particle from its continuity sum
        //  sum_b m_b iE_b u_ab . grad_a W_ab, its drift velocity drdt and
        //  the gradient of the fluid fraction (nullptr without grains)
        virtual scalar continuityRate
        (
            const scalar sum,
            const scalar eps,
            const scalar rhoBar,
            const vector& drdt,
            const vector* gradEps
        ) const = 0;

        //- The factors iE of all particles and, with pressure, their P
        virtual void pairFactors
        (
            const taitEquationOfState& eos,
            const UList<scalar>& rhoBar,
            const UList<scalar>& eps,
            const bool pressure,
            scalar* __restrict__ invEps,
            scalar* __restrict__ P,
            const bool parallel
        ) const = 0;

        //- Does the fluid keep its own density rho = rhoBar/eps where the
        //  grains change eps (eps drifts with the particle between the
        //  coupling's updates, rhoBar is scaled with eps at them)?
        virtual bool holdsFluidDensity() const = 0;
};


/*---------------------------------------------------------------------------*\
                    Class pressureGradientForm Declaration
\*---------------------------------------------------------------------------*/

//- A form's pairFactors from its per-particle functions, called without
//  virtual dispatch (Form derives from pressureGradientForm<Form>)
template<class Form>
class pressureGradientForm
:
    public pressureGradient
{
public:

    // Member Functions

        //- The factors of all particles
        virtual void pairFactors
        (
            const taitEquationOfState& eos,
            const UList<scalar>& rhoBar,
            const UList<scalar>& eps,
            const bool pressure,
            scalar* __restrict__ invEps,
            scalar* __restrict__ P,
            const bool parallel
        ) const
        {
            const Form& form = static_cast<const Form&>(*this);
            const label n = rhoBar.size();

            #pragma omp parallel for schedule(static) if(parallel)
            for (label i = 0; i < n; ++i)
            {
                invEps[i] = form.Form::invEps(eps[i]);
                if (pressure)
                {
                    P[i] = form.Form::pressureTerm
                    (
                        eos.p(rhoBar[i], eps[i]), rhoBar[i], eps[i]
                    );
                }
            }
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
