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

\*---------------------------------------------------------------------------*/

#include "shepardRamp.H"
#include "readBounded.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace wetnessModels
{
    defineTypeNameAndDebug(shepardRamp, 0);
    addToRunTimeSelectionTable(wetnessModel, shepardRamp, dictionary);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::wetnessModels::shepardRamp::shepardRamp
(
    const scalar shepardDry,
    const scalar shepardWet
)
:
    wetnessModel(),
    shepardDry_(shepardDry),
    shepardWet_(shepardWet)
{
    if (!(shepardDry_ > 0 && shepardWet_ > shepardDry_))
    {
        FatalErrorInFunction
            << "need 0 < shepardDry < shepardWet, got shepardDry "
            << shepardDry_ << ", shepardWet " << shepardWet_
            << exit(FatalError);
    }
}


Foam::wetnessModels::shepardRamp::shepardRamp
(
    const dictionary& dict,
    const kernelCutFraction&
)
:
    shepardRamp
    (
        readBounded
        (
            dict.optionalSubDict(typeName + "Coeffs"), "shepardDry", 0.2, 0, 1
        ),
        readBounded
        (
            dict.optionalSubDict(typeName + "Coeffs"), "shepardWet", 0.8, 0, 1
        )
    )
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::wetnessModels::shepardRamp::drySum(const scalar) const
{
    return shepardDry_;
}


Foam::scalar Foam::wetnessModels::shepardRamp::wetSum(const scalar) const
{
    return shepardWet_;
}


Foam::scalar Foam::wetnessModels::shepardRamp::wetness
(
    const scalar S,
    const scalar
) const
{
    return wetness(S);
}


void Foam::wetnessModels::shepardRamp::writeInfo(Ostream& os) const
{
    os  << typeName << " (Shepard sum dry/wet " << shepardDry_ << "/"
        << shepardWet_ << ")";
}


// ************************************************************************* //
