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

#include "diFelice.H"
#include "addToRunTimeSelectionTable.H"
#include "mathematicalConstants.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace dragModels
{
    defineTypeNameAndDebug(diFelice, 0);
    addToRunTimeSelectionTable(dragModel, diFelice, dictionary);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::dragModels::diFelice::diFelice(const dictionary& dict)
:
    dragModel(dict, typeName)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::dragModels::diFelice::Cd(const scalar Re)
{
    return sqr(0.63 + 4.8/sqrt(max(Re, SMALL)));
}


Foam::scalar Foam::dragModels::diFelice::chi(const scalar Re)
{
    return 3.7 - 0.65*exp(-0.5*sqr(1.5 - log10(max(Re, SMALL))));
}


Foam::scalar Foam::dragModels::diFelice::K
(
    const scalar d,
    const scalar eps,
    const scalar magUr,
    const scalar rhoF,
    const scalar nu
) const
{
    // C_d |Ur|, finite at zero slip
    const scalar CdMagUr = sqr(0.63*sqrt(magUr) + 4.8*sqrt(nu/(eps*d)));

    return
        0.125*constant::mathematical::pi*rhoF*sqr(d)
       *pow(eps, 2 - chi(Re(d, eps, magUr, nu)))*CdMagUr;
}

// ************************************************************************* //
