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

#include "submergedFraction.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace wetnessModels
{
    defineTypeNameAndDebug(submergedFraction, 0);
    addToRunTimeSelectionTable(wetnessModel, submergedFraction, dictionary);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::wetnessModels::submergedFraction::submergedFraction
(
    const kernelCutFraction& gamma
)
:
    wetnessModel(),
    gamma_(gamma)
{
    if (!(gamma_.support() > 0))
    {
        FatalErrorInFunction
            << "submergedFraction wetness needs a kernel" << exit(FatalError);
    }
}


Foam::wetnessModels::submergedFraction::submergedFraction
(
    const dictionary& dict,
    const kernelCutFraction& gamma
)
:
    submergedFraction(gamma)
{
    for (const word key : {"shepardDry", "shepardWet"})
    {
        if (dict.found(key, keyType::LITERAL))
        {
            FatalIOErrorInFunction(dict)
                << "'" << key << "' belongs to 'wetness shepardRamp'"
                << " and has no effect with 'wetness " << typeName
                << "' in " << dict.name() << exit(FatalIOError);
        }
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::wetnessModels::submergedFraction::drySum
(
    const scalar d
) const
{
    return gamma_(0.5*d);
}


Foam::scalar Foam::wetnessModels::submergedFraction::wetSum
(
    const scalar d
) const
{
    return 1 - gamma_(0.5*d);
}


Foam::scalar Foam::wetnessModels::submergedFraction::wetness
(
    const scalar S,
    const scalar d
) const
{
    // Depth of the centre under a plane surface with this Shepard sum
    const scalar r = 0.5*d;
    if (S <= gamma_(r))
    {
        return 0;
    }
    if (S >= 1 - gamma_(r))
    {
        return 1;
    }
    const scalar z = S >= 0.5 ? gamma_.distance(1 - S) : -gamma_.distance(S);

    // Submerged volume fraction of the sphere (spherical cap)
    const scalar zeta = z < -r ? -1 : (z > r ? 1 : z/r);
    return 0.25*sqr(1 + zeta)*(2 - zeta);
}


// ************************************************************************* //
