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

#include "transportVelocity.H"
#include "Switch.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(transportVelocity, 0);
    defineRunTimeSelectionTable(transportVelocity, dictionary);
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::transportVelocity::transportVelocity(const dictionary& dict)
:
    coeff_(dict.lookupOrDefault<scalar>("xsph", 0.5)),
    continuityWithDrift_
    (
        dict.lookupOrDefault<Switch>("xsphContinuity", false)
    )
{
    if (!(coeff_ >= 0 && coeff_ <= 1))
    {
        FatalIOErrorInFunction(dict)
            << "entry 'xsph' must be in [0, 1], got " << coeff_
            << exit(FatalIOError);
    }
}


// * * * * * * * * * * * * * * * * Selectors * * * * * * * * * * * * * * * * //

Foam::autoPtr<Foam::transportVelocity> Foam::transportVelocity::New
(
    const dictionary& sphDict
)
{
    const word modelType
    (
        sphDict.lookupOrDefault<word>("transportVelocity", "boundedXsph")
    );

    auto cstrIter = dictionaryConstructorTablePtr_->cfind(modelType);

    if (!cstrIter.found())
    {
        FatalIOErrorInFunction(sphDict)
            << "unknown transportVelocity " << modelType
            << ", valid types: "
            << dictionaryConstructorTablePtr_->sortedToc()
            << exit(FatalIOError);
    }

    return cstrIter()(sphDict);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::transportVelocity::writeInfo(Ostream& os) const
{
    os  << type() << ' ' << coeff_
        << (continuityWithDrift_ ? " (continuity with the drift)" : "");
}


// ************************************************************************* //
