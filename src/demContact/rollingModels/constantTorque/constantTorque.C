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

#include "constantTorque.H"
#include "checkKeywords.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace rollingResistanceModels
{
    defineTypeNameAndDebug(constantTorque, 0);
    addToRunTimeSelectionTable
    (
        rollingResistanceModel,
        constantTorque,
        dictionary
    );
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::rollingResistanceModels::constantTorque::constantTorque
(
    const dictionary& dict
)
:
    rollingResistanceModel(dict, typeName),
    mu_(coeffDict_.get<scalar>("mu"))
{
    checkModelCoeffs(dict, typeName, wordList({"mu"}));
    if (mu_ < 0)
    {
        FatalIOErrorInFunction(coeffDict_)
            << "entry 'mu' must be >= 0, got " << mu_ << nl
            << exit(FatalIOError);
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::vector Foam::rollingResistanceModels::constantTorque::torque
(
    const contactPair& c,
    const scalar Fn
) const
{
    const scalar w = mag(c.omegaRel);
    if (w <= 0)
    {
        return Zero;
    }
    const scalar M = min(mu_*c.Rstar*mag(Fn), c.Istar*w/c.deltaT);
    return (-M/w)*c.omegaRel;
}


// ************************************************************************* //
