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

#include "molteniColagrossi.H"
#include "checkKeywords.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(molteniColagrossi, 0);
    addToRunTimeSelectionTable
    (
        densityDiffusion,
        molteniColagrossi,
        dictionary
    );
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::molteniColagrossi::molteniColagrossi
(
    const dictionary& sphDict,
    const dictionary& coeffs
)
:
    densityDiffusion(coeffs.lookupOrDefault<scalar>("delta", 0.1)),
    hydrostatic_
    (
        coeffs.lookupOrDefault<Switch>("hydrostaticCorrection", true)
    )
{
    checkKeywords
    (
        coeffs,
        "densityDiffusion",
        wordList
        ({
            "type", "delta", "hydrostaticCorrection",
            "renormalisationInterval"
        })
    );
    if (coeffs.found("renormalisationInterval"))
    {
        FatalIOErrorInFunction(sphDict)
            << "entry 'densityDiffusion/renormalisationInterval' is"
            << " for type deltaSPH: molteniColagrossi has no"
            << " renormalisation" << exit(FatalIOError);
    }
    if (!(delta_ > 0))
    {
        FatalIOErrorInFunction(sphDict)
            << "entry 'densityDiffusion/delta' must be > 0, got "
            << delta_ << exit(FatalIOError);
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::vector Foam::molteniColagrossi::linearField
(
    const scalar rho0,
    const vector& g,
    const scalar c
) const
{
    return hydrostatic_ ? rho0*g/sqr(c) : vector::zero;
}


void Foam::molteniColagrossi::writeInfo(Ostream& os) const
{
    os  << type() << " (delta " << delta_
        << (hydrostatic_ ? ", hydrostatic correction)" : ")");
}


// ************************************************************************* //
