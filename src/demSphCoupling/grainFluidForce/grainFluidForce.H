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
    Foam::grainFluidForce

Description
    Interaction force of the fluid on one grain, from the fluid state
    interpolated to the grain (Markauskas et al., after Oschmann et al.
    2014, where the drag absorbs the pressure-gradient force caused by the
    slip and the rest of the pressure gradient is hydrostatic):

    \f[
        F_{int} = w \left( \frac{F_D}{\varepsilon} - V \rho_f g \right)
    \f]

    F_D from the selected dragModel at the grain's fluid fraction eps and
    slip u_f - v.

    The wetness w in [0, 1] of a grain near or above the free surface
    comes from the selected wetnessModel (submergedFraction, shepardRamp),
    of the Shepard sum S = sum_a V_a W_ai of the fluid particles around the
    grain; near a wall S is first divided by the open fraction of the
    grain's kernel, 1 - gamma(d) (kernelCutFraction), so that a grain on
    a wall under water gets its full buoyancy (see localAveraging).

SourceFiles
    grainFluidForceI.H

\*---------------------------------------------------------------------------*/

#ifndef grainFluidForce_H
#define grainFluidForce_H

#include "dragModel.H"
#include "wetnessModel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                       Class grainFluidForce Declaration
\*---------------------------------------------------------------------------*/

class grainFluidForce
{
    // Private Data

        //- Drag law
        const dragModel& drag_;

        //- Fluid density
        const scalar rhoF_;

        //- Fluid kinematic viscosity
        const scalar nu_;

        //- Gravity
        const vector g_;

        //- Wetness law (held by reference)
        const wetnessModel& wetness_;


public:

    // Constructors

        //- Construct from components; the wetness law is held by
        //  reference
        grainFluidForce
        (
            const dragModel& drag,
            const scalar rhoF,
            const scalar nu,
            const vector& g,
            const wetnessModel& wetness
        );


    // Member Functions

        //- The drag law
        inline const dragModel& drag() const;

        //- Fluid density
        inline scalar rhoF() const;

        //- Fluid kinematic viscosity
        inline scalar nu() const;

        //- Gravity
        inline const vector& g() const;

        //- The wetness law
        inline const wetnessModel& wetnessLaw() const;

        //- Shepard sum at or below which a grain of diameter d is dry
        inline scalar drySum(const scalar d) const;

        //- Shepard sum at or above which a grain of diameter d is wet
        inline scalar wetSum(const scalar d) const;

        //- Wetness in [0, 1] of a grain of diameter d with Shepard sum S
        inline scalar wetness(const scalar S, const scalar d) const;

        //- Can a wall's open fraction (in [1/2, 1]) change the wetness of
        //  a grain of diameter d with Shepard sum S:
        //  drySum(d) < 2 S and S < wetSum(d)
        inline bool needsOpenFraction(const scalar S, const scalar d) const;

        //- Interaction force w (F_D/eps - V rho_f g) on a grain of
        //  diameter d at fluid fraction eps, slip Ur = u_f - v, wetness w
        inline vector F
        (
            const scalar d,
            const scalar eps,
            const vector& Ur,
            const scalar w
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#include "grainFluidForceI.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
