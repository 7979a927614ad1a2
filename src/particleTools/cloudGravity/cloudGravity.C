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

#include "cloudGravity.H"
#include "uniformDimensionedFields.H"

// * * * * * * * * * * * * * * * Global Functions  * * * * * * * * * * * * * //

Foam::vector Foam::cloudGravity(const Time& runTime, const word& cloudName)
{
    const word gName("g");
    if (runTime.foundObject<uniformDimensionedVectorField>(gName))
    {
        return
            runTime.lookupObject<uniformDimensionedVectorField>(gName)
           .value();
    }

    IOobject gIO
    (
        gName,
        runTime.constant(),
        runTime,
        IOobject::MUST_READ,
        IOobject::NO_WRITE,
        false
    );
    if (gIO.typeHeaderOk<uniformDimensionedVectorField>(true))
    {
        return uniformDimensionedVectorField(gIO).value();
    }

    Info<< cloudName << ": no " << runTime.constant()/gName
        << ", gravity is zero" << endl;
    return Zero;
}


// ************************************************************************* //
