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
    Foam::wetnessModels::shepardRamp

Description
    Wetness of a grain as a linear ramp of its Shepard sum S:

    \f[
        w = \mathrm{clamp}\left(
            \frac{S - S_{dry}}{S_{wet} - S_{dry}}, 0, 1 \right)
    \f]

    Robust to the scatter of S but wide: a light grain floats deep (PP at
    S ~ 0.77 with 0.2 and 0.8).

Usage
    constant/couplingProperties (entries inline or in shepardRampCoeffs):
    \table
        Property   | Description                  | Required | Default
        wetness    | shepardRamp                  | yes      |
        shepardDry | S_dry, in (0, 1]             | no       | 0.2
        shepardWet | S_wet, in (0, 1], > S_dry    | no       | 0.8
    \endtable

SourceFiles
    shepardRamp.C

\*---------------------------------------------------------------------------*/

#ifndef wetnessModels_shepardRamp_H
#define wetnessModels_shepardRamp_H

#include "wetnessModel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace wetnessModels
{

/*---------------------------------------------------------------------------*\
                        Class shepardRamp Declaration
\*---------------------------------------------------------------------------*/

class shepardRamp
:
    public wetnessModel
{
    // Private Data

        //- Shepard sum below which a grain is dry
        const scalar shepardDry_;

        //- Shepard sum above which a grain is fully immersed
        const scalar shepardWet_;


public:

    //- Runtime type information
    TypeName("shepardRamp");


    // Constructors

        //- Construct from the two thresholds
        explicit shepardRamp
        (
            const scalar shepardDry = 0.2,
            const scalar shepardWet = 0.8
        );

        //- Construct from constant/couplingProperties
        shepardRamp(const dictionary& dict, const kernelCutFraction&);


    //- Destructor
    virtual ~shepardRamp() = default;


    // Member Functions

        //- Shepard sum below which a grain is dry
        scalar shepardDry() const
        {
            return shepardDry_;
        }

        //- Shepard sum above which a grain is fully immersed
        scalar shepardWet() const
        {
            return shepardWet_;
        }

        //- The ramp w(S)
        scalar wetness(const scalar S) const
        {
            const scalar w = (S - shepardDry_)/(shepardWet_ - shepardDry_);
            return w < 0 ? 0 : (w > 1 ? 1 : w);
        }

        //- S_dry
        virtual scalar drySum(const scalar d) const;

        //- S_wet
        virtual scalar wetSum(const scalar d) const;

        //- The ramp w(S), whatever d
        virtual scalar wetness(const scalar S, const scalar d) const;

        //- Write the model and its thresholds
        virtual void writeInfo(Ostream& os) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace wetnessModels
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
