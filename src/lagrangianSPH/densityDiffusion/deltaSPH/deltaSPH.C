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

#include "deltaSPH.H"
#include "checkKeywords.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(deltaSPH, 0);
    addToRunTimeSelectionTable(densityDiffusion, deltaSPH, dictionary);
}

constexpr Foam::scalar Foam::deltaSPH::minRenormalisationTrace;
constexpr Foam::scalar Foam::deltaSPH::minRenormalisationIsotropy;


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::deltaSPH::deltaSPH
(
    const dictionary& sphDict,
    const dictionary& coeffs
)
:
    densityDiffusion(coeffs.lookupOrDefault<scalar>("delta", 0.1)),
    renormalisationInterval_
    (
        coeffs.lookupOrDefault<label>("renormalisationInterval", 1)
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
    // The renormalised gradient removes every linear density field, the
    // hydrostatic one included
    if (coeffs.found("hydrostaticCorrection"))
    {
        FatalIOErrorInFunction(sphDict)
            << "entry 'densityDiffusion/hydrostaticCorrection' is"
            << " for type molteniColagrossi: deltaSPH subtracts the"
            << " local density gradient, the hydrostatic one included"
            << exit(FatalIOError);
    }
    if (!(delta_ > 0))
    {
        FatalIOErrorInFunction(sphDict)
            << "entry 'densityDiffusion/delta' must be > 0, got "
            << delta_ << exit(FatalIOError);
    }
    if (renormalisationInterval_ < 1)
    {
        FatalIOErrorInFunction(sphDict)
            << "entry 'densityDiffusion/renormalisationInterval'"
            << " must be at least 1 (force sweeps), got "
            << renormalisationInterval_ << exit(FatalIOError);
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::deltaSPH::writeInfo(Ostream& os) const
{
    os  << type() << " (delta " << delta_;
    if (renormalisationInterval_ > 1)
    {
        os  << ", moments every " << renormalisationInterval_
            << " force sweeps";
    }
    os  << ')';
}


// ************************************************************************* //
