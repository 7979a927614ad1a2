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

#include "hooke.H"
#include "checkKeywords.H"
#include "mathematicalConstants.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace normalContactModels
{
    defineTypeNameAndDebug(hooke, 0);
    addToRunTimeSelectionTable(normalContactModel, hooke, dictionary);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::normalContactModels::hooke::hooke(const dictionary& dict)
:
    normalContactModel(dict, typeName),
    k_(coeffDict_.get<scalar>("stiffness"))
{
    checkModelCoeffs(dict, typeName, wordList({"stiffness"}));
    if (!(k_ > 0))
    {
        FatalIOErrorInFunction(coeffDict_)
            << "entry 'stiffness' must be > 0, got " << k_ << nl
            << exit(FatalIOError);
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::normalContactModels::hooke::contactTime
(
    const scalar Rstar,
    const scalar mstar,
    const scalar Estar,
    const scalar v
) const
{
    return constant::mathematical::pi*sqrt(mstar/k_);
}


// ************************************************************************* //
