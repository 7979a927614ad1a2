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
    Foam::densityDiffusion

Description
    Abstract base of the density diffusions of the fluid's continuity,
    selected by the 'type' entry of the 'densityDiffusion' dictionary of
    constant/sphProperties (default none, the paper's scheme):
    \verbatim
        D rhoBar_a/Dt += delta h c eps_a sum_b 2 V_b psi_ab
                         (r_ab . grad_a W_ab)/(r_ab^2 + (0.1 h)^2)
    \endverbatim
    with psi_ab the departure of rho_a - rho_b (intrinsic densities
    rhoBar/eps) from a linear density field, which each model defines.
    The pair sweeps are compiled for each model: its nested type pairTerm
    gives the departure as a branch-free inline function, and the table
    of sphCloudSweeps.C instantiates the sweeps for it (one line a model
    and kernel).  Virtual functions stay outside the pair loops.

Usage
    In constant/sphProperties:
    \verbatim
    densityDiffusion
    {
        type        molteniColagrossi;  // none | molteniColagrossi | deltaSPH
        delta       0.1;                // the model's entries, or in
                                        // <type>Coeffs { }
    }
    \endverbatim

SourceFiles
    densityDiffusion.C
    densityDiffusionNew.C

\*---------------------------------------------------------------------------*/

#ifndef densityDiffusion_H
#define densityDiffusion_H

#include "dictionary.H"
#include "vector.H"
#include "autoPtr.H"
#include "runTimeSelectionTables.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                      Class densityDiffusion Declaration
\*---------------------------------------------------------------------------*/

class densityDiffusion
{
protected:

    // Protected Data

        //- The coefficient delta (0: no diffusion)
        scalar delta_;


public:

    //- Runtime type information
    TypeName("densityDiffusion");


    // Declare run-time constructor selection table

        declareRunTimeSelectionTable
        (
            autoPtr,
            densityDiffusion,
            dictionary,
            (
                const dictionary& sphDict,
                const dictionary& coeffs
            ),
            (sphDict, coeffs)
        );


    // Constructors

        //- Construct with the coefficient delta
        explicit densityDiffusion(const scalar delta);


    // Selectors

        //- Select from the 'densityDiffusion' dictionary of sphDict
        //  (constant/sphProperties); absent: none
        static autoPtr<densityDiffusion> New(const dictionary& sphDict);


    //- Destructor
    virtual ~densityDiffusion() = default;


    // Member Functions

        //- The coefficient delta
        scalar delta() const
        {
            return delta_;
        }

        //- Does the model use the renormalised density gradient (summed
        //  in the force sweep, taken in the next density sweep)?
        virtual bool renormalised() const
        {
            return false;
        }

        //- Force sweeps between two sums of the moment matrix M_a
        virtual label renormalisationInterval() const
        {
            return 1;
        }

        //- The linear density field rho0 g/c^2 taken out of the diffused
        //  difference (hydrostatic correction), zero if none
        virtual vector linearField
        (
            const scalar rho0,
            const vector& g,
            const scalar c
        ) const
        {
            return Zero;
        }

        //- Write the model and its settings in one line
        virtual void writeInfo(Ostream& os) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
