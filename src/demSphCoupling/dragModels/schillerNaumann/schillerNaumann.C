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

#include "schillerNaumann.H"
#include "checkKeywords.H"
#include "addToRunTimeSelectionTable.H"
#include "mathematicalConstants.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace dragModels
{
    defineTypeNameAndDebug(schillerNaumann, 0);
    addToRunTimeSelectionTable(dragModel, schillerNaumann, dictionary);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::dragModels::schillerNaumann::schillerNaumann(const dictionary& dict)
:
    dragModel(dict, typeName),
    n_(coeffs_.getOrDefault<scalar>("n", 3.65))
{
    checkModelCoeffs(dict, typeName, wordList({"n"}));
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::dragModels::schillerNaumann::Cd(const scalar Re)
{
    if (Re > 1000)
    {
        return 0.44;
    }
    const scalar ReS = max(Re, SMALL);
    return 24/ReS*(1 + 0.15*pow(ReS, 0.687));
}


Foam::scalar Foam::dragModels::schillerNaumann::K
(
    const scalar d,
    const scalar eps,
    const scalar magUr,
    const scalar rhoF,
    const scalar nu
) const
{
    const scalar Rep = Re(d, eps, magUr, nu);

    // C_d |Ur|, finite at zero slip
    const scalar CdMagUr =
        Rep > 1000
      ? 0.44*magUr
      : 24*nu/(eps*d)*(1 + 0.15*pow(Rep, 0.687));

    return 0.125*constant::mathematical::pi*rhoF*sqr(d)*pow(eps, 2 - n_)*CdMagUr;
}

// ************************************************************************* //
