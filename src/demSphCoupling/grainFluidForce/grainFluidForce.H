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

    The wetness w in [0, 1] handles grains near or above the free surface,
    from the Shepard sum S = sum_a V_a W_ai of the fluid particles around
    the grain (S ~ 1 inside the fluid, ~ 1/2 on a flat free surface, 0 in
    air).  Two laws:

      - submergedFraction (the default, constructed with the kernel's
        kernelWallShare gamma): the free surface is taken as a plane, at
        the depth z of the grain's centre that gives this S
        (S = 1 - gamma(z) below the surface, gamma(-z) above), and w is
        the submerged volume fraction of the sphere of radius r there,

            w = (1 + zeta)^2 (2 - zeta)/4,   zeta = clamp(z/r, -1, 1).

        A grain floats where w = rho_p/rho_f, as a sphere does: PP
        (950 kg/m3) with its centre 0.72 r under the surface.  The grain
        is dry for S <= gamma(r) and fully wet for S >= 1 - gamma(r): at
        h = 16 mm and d = 3.5 mm, 0.42 and 0.58.
      - shepardRamp: a linear ramp
            w = clamp((S - shepardDry)/(shepardWet - shepardDry), 0, 1),
        e.g. 0.2 and 0.8: robust to the scatter of S but wide, so that a
        light grain floats deep: PP at S ~ 0.77, about 0.4 h under the
        surface (6 mm, 3.7 radii, at h = 16 mm).

    Both give the full force deep in the fluid, none in air (no division
    by a vanishing S).

    Near a wall the kernel is cut: a grain at distance d from the wall,
    however deep, sees at most the open fraction 1 - gamma(d) of a full
    kernel (kernelWallShare; 1/2 at the wall).  The wetness is taken of
    S/(1 - gamma), so that a grain on the drum's shell or a lifter under
    water gets its full buoyancy, while one on a lifter in air (S ~ 0) still
    gets none.  Since 1 - gamma >= 1/2, only grains with 2 S above the dry
    limit and S below the wet one can change (needsOpenFraction): the
    others need no wall query.

SourceFiles
    grainFluidForceI.H

\*---------------------------------------------------------------------------*/

#ifndef grainFluidForce_H
#define grainFluidForce_H

#include "dragModel.H"
#include "kernelWallShare.H"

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

        //- The kernel's share beyond a plane (submergedFraction), null
        //  for the shepardRamp
        const kernelWallShare* surface_;


public:

    // Constructors

        //- Construct from components, wetness shepardRamp
        grainFluidForce
        (
            const dragModel& drag,
            const scalar rhoF,
            const scalar nu,
            const vector& g,
            const scalar shepardDry = 0.2,
            const scalar shepardWet = 0.8
        );

        //- Construct from components, wetness submergedFraction with the
        //  kernel's share beyond a plane (held by reference)
        grainFluidForce
        (
            const dragModel& drag,
            const scalar rhoF,
            const scalar nu,
            const vector& g,
            const kernelWallShare& surface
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

        //- Is the wetness the submerged fraction (else the ramp)
        inline bool submergedFraction() const;

        //- Shepard sum below which a grain is dry (shepardRamp)
        inline scalar shepardDry() const;

        //- Shepard sum above which a grain is fully immersed (shepardRamp)
        inline scalar shepardWet() const;

        //- Shepard sum at or below which a grain of diameter d is dry
        inline scalar drySum(const scalar d) const;

        //- Shepard sum at or above which a grain of diameter d is wet
        inline scalar wetSum(const scalar d) const;

        //- Wetness w(S) in [0, 1] of the shepardRamp
        inline scalar wetness(const scalar S) const;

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
