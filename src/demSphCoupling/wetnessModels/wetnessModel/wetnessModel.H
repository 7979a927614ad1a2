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
    Foam::wetnessModel

Description
    Base class of the wetness w in [0, 1] of a grain near or above the free
    surface: the fraction of the interaction force it gets
    (grainFluidForce), from the Shepard sum S = sum_a V_a W_ai of the fluid
    particles around it (S ~ 1 inside the fluid, ~ 1/2 on a flat free
    surface, 0 in air) and its diameter d.

    Every model gives w = 0 for S <= drySum(d) and w = 1 for S >= wetSum(d)
    (the full force deep in the fluid, none in air, no division by a
    vanishing S).  Near a wall the Shepard sum is divided by the open
    fraction o in [1/2, 1] of the kernel first; that can change w only if
    needsOpenFraction(S, d): drySum(d) < 2 S and S < wetSum(d).

    Models:
      - submergedFraction (the default): the submerged volume fraction of
        the sphere under a plane surface that gives this S;
      - shepardRamp: a linear ramp of S.

Usage
    constant/couplingProperties:
    \table
        Property | Description                        | Required | Default
        wetness  | submergedFraction or shepardRamp   | no       | submergedFraction
    \endtable
    and the model's entries, inline or in <model>Coeffs.

SourceFiles
    wetnessModel.C
    wetnessModelNew.C

\*---------------------------------------------------------------------------*/

#ifndef wetnessModel_H
#define wetnessModel_H

#include "dictionary.H"
#include "runTimeSelectionTables.H"
#include "kernelCutFraction.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                        Class wetnessModel Declaration
\*---------------------------------------------------------------------------*/

class wetnessModel
{
public:

    //- Runtime type information
    TypeName("wetnessModel");


    // Declare run-time constructor selection table

        declareRunTimeSelectionTable
        (
            autoPtr,
            wetnessModel,
            dictionary,
            (const dictionary& dict, const kernelCutFraction& cut),
            (dict, cut)
        );


    // Constructors

        //- Default construct
        wetnessModel() = default;

        //- No copy construct
        wetnessModel(const wetnessModel&) = delete;

        //- No copy assignment
        void operator=(const wetnessModel&) = delete;


    // Selectors

        //- Select by the 'wetness' entry of constant/couplingProperties
        //  (default submergedFraction); cut is the fluid kernel's cut
        //  fraction, held by reference where a model needs it
        static autoPtr<wetnessModel> New
        (
            const dictionary& dict,
            const kernelCutFraction& cut
        );


    //- Destructor
    virtual ~wetnessModel() = default;


    // Member Functions

        //- Shepard sum at or below which a grain of diameter d is dry
        virtual scalar drySum(const scalar d) const = 0;

        //- Shepard sum at or above which a grain of diameter d is wet
        virtual scalar wetSum(const scalar d) const = 0;

        //- Wetness in [0, 1] of a grain of diameter d with Shepard sum S
        virtual scalar wetness(const scalar S, const scalar d) const = 0;

        //- Can an open fraction in [1/2, 1] change the wetness of a grain
        //  of diameter d with Shepard sum S
        bool needsOpenFraction(const scalar S, const scalar d) const
        {
            return 2*S > drySum(d) && S < wetSum(d);
        }

        //- Write the model and its settings (one line of the log)
        virtual void writeInfo(Ostream& os) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
