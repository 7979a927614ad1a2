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
    Foam::deltaSPH

Description
    The delta-SPH density diffusion (Antuono et al. 2010): the departure
    from the local linear field by the renormalised density gradients,
    \verbatim
        psi_ab = rho_a - rho_b - (<grad rho>_a + <grad rho>_b) . r_ab/2
        <grad rho>_a = M_a^-1 sum_b V_b (rho_b - rho_a) grad_a W_ab
        M_a = sum_b V_b (r_b - r_a) grad_a W_ab
    \endverbatim
    exact for a linear field where the kernel is cut too, so it keeps the
    bulk's density consistent with its spacing at free surfaces and
    walls.  The gradients are summed in the force sweep and taken in the
    next density sweep; M_a (positions only, the identity in the bulk) can
    be summed every renormalisationInterval force sweeps: it changes by a
    few 1e-3 a step, and its six sums are half the cost of the gradient.
    It is summed afresh at a run's first sweep, after each write time and
    after particles were added, so that a restart repeats the run.  Where
    M_a is near singular (trace below 0.3, or 27 det M/tr(M)^3 below 0.1:
    spray) the plain sum is used.

Usage
    \verbatim
    densityDiffusion
    {
        type                    deltaSPH;
        delta                   0.1;    // optional, > 0
        renormalisationInterval 1;      // optional, >= 1 force sweeps
    }
    \endverbatim

SourceFiles
    deltaSPH.C

\*---------------------------------------------------------------------------*/

#ifndef deltaSPH_H
#define deltaSPH_H

#include "densityDiffusion.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                          Class deltaSPH Declaration
\*---------------------------------------------------------------------------*/

class deltaSPH
:
    public densityDiffusion
{
    // Private Data

        //- Force sweeps between two sums of the moment matrix
        label renormalisationInterval_;


public:

    //- M_a is taken as singular below these (see above)
    static constexpr scalar minRenormalisationTrace = 0.3;
    static constexpr scalar minRenormalisationIsotropy = 0.1;

    //- The pair term of the sweeps: rho_ab less the mean gradient (gs,
    //  the sum of both particles' gradients) along r_ab
    struct pairTerm
    {
        static constexpr bool active = true;
        static constexpr bool renormalised = true;

        static inline scalar departure
        (
            const scalar rhoab,
            const scalar dx, const scalar dy, const scalar dz,
            const scalar, const scalar, const scalar,
            const scalar gsx, const scalar gsy, const scalar gsz
        )
        {
            return rhoab - 0.5*(gsx*dx + gsy*dy + gsz*dz);
        }
    };


    //- Runtime type information
    TypeName("deltaSPH");


    // Constructors

        //- Construct from constant/sphProperties and the coefficients
        deltaSPH(const dictionary& sphDict, const dictionary& coeffs);


    // Member Functions

        //- Uses the renormalised gradient
        virtual bool renormalised() const
        {
            return true;
        }

        //- Force sweeps between two sums of M_a
        virtual label renormalisationInterval() const
        {
            return renormalisationInterval_;
        }

        //- Write the model and its settings
        virtual void writeInfo(Ostream& os) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
