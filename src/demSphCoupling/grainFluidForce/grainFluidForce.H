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

    The wetness w in [0, 1] handles grains near or above the free surface.
    It is a linear ramp of the Shepard sum S = sum_a V_a W_ai of the fluid
    particles around the grain (S ~ 1 inside the fluid, ~ 1/2 on a flat
    free surface, 0 in air):

        w = clamp((S - shepardDry)/(shepardWet - shepardDry), 0, 1)

    With the defaults shepardDry 0.2, shepardWet 0.8 a grain deep in the
    fluid (S > 0.8, robust to the +-few % scatter of S in disordered SPH)
    gets the full force, a grain centred on the free surface (S = 1/2)
    half of drag and buoyancy (the submerged fraction of a sphere centred on
    the surface), and a grain in air (S < 0.2, at most a few fluid particles
    at the edge of its kernel) none: no drag, no buoyancy, no division by a
    vanishing S.

SourceFiles
    grainFluidForceI.H

\*---------------------------------------------------------------------------*/

#ifndef grainFluidForce_H
#define grainFluidForce_H

#include "dragModel.H"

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

        //- Shepard sum below which a grain is dry
        const scalar shepardDry_;

        //- Shepard sum above which a grain is fully immersed
        const scalar shepardWet_;


public:

    // Constructors

        //- Construct from components
        grainFluidForce
        (
            const dragModel& drag,
            const scalar rhoF,
            const scalar nu,
            const vector& g,
            const scalar shepardDry = 0.2,
            const scalar shepardWet = 0.8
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

        //- Shepard sum below which a grain is dry
        inline scalar shepardDry() const;

        //- Shepard sum above which a grain is fully immersed
        inline scalar shepardWet() const;

        //- Wetness w(S) in [0, 1] of a grain with Shepard sum S
        inline scalar wetness(const scalar S) const;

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
