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
    Foam::wetnessModels::submergedFraction

Description
    Wetness of a grain as the submerged volume fraction of the sphere under
    a plane free surface: the surface is placed at the depth z of the
    grain's centre that gives its Shepard sum S (S = 1 - gamma(z) below the
    surface, gamma(-z) above, gamma the kernel's cut fraction,
    kernelCutFraction), and with r = d/2

    \f[
        w = \frac{(1 + \zeta)^2 (2 - \zeta)}{4},
        \quad \zeta = \mathrm{clamp}(z/r, -1, 1)
    \f]

    (spherical cap).  A grain floats where w = rho_p/rho_f, as a sphere
    does; it is dry for S <= gamma(r) and wet for S >= 1 - gamma(r).

Usage
    constant/couplingProperties:
    \verbatim
    wetness         submergedFraction;      // the default
    \endverbatim
    It has no entries; shepardDry and shepardWet are an error with it.

SourceFiles
    submergedFraction.C

\*---------------------------------------------------------------------------*/

#ifndef wetnessModels_submergedFraction_H
#define wetnessModels_submergedFraction_H

#include "wetnessModel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace wetnessModels
{

/*---------------------------------------------------------------------------*\
                     Class submergedFraction Declaration
\*---------------------------------------------------------------------------*/

class submergedFraction
:
    public wetnessModel
{
    // Private Data

        //- The kernel's cut fraction gamma (held by reference)
        const kernelCutFraction& gamma_;


public:

    //- Runtime type information
    TypeName("submergedFraction");


    // Constructors

        //- Construct for the kernel's cut fraction (held by reference)
        explicit submergedFraction(const kernelCutFraction& gamma);

        //- Construct from constant/couplingProperties
        submergedFraction
        (
            const dictionary& dict,
            const kernelCutFraction& gamma
        );


    //- Destructor
    virtual ~submergedFraction() = default;


    // Member Functions

        //- Shepard sum at or below which a grain of diameter d is dry
        virtual scalar drySum(const scalar d) const;

        //- Shepard sum at or above which a grain of diameter d is wet
        virtual scalar wetSum(const scalar d) const;

        //- Submerged volume fraction of the grain
        virtual scalar wetness(const scalar S, const scalar d) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace wetnessModels
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
