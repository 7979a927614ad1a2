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

Function
    Foam::readBounded

Description
    Read an optional scalar entry that must lie in (lower, upper]; a value
    outside is a FatalIOError naming the entry and the bounds.

SourceFiles
    readBounded.H

\*---------------------------------------------------------------------------*/

#ifndef readBounded_H
#define readBounded_H

#include "dictionary.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

//- The entry key of dict (default deflt), in (lower, upper]
inline scalar readBounded
(
    const dictionary& dict,
    const word& key,
    const scalar deflt,
    const scalar lower,
    const scalar upper
)
{
    const scalar value = dict.getOrDefault<scalar>(key, deflt);
    if (!(value > lower && value <= upper))
    {
        FatalIOErrorInFunction(dict)
            << "entry '" << key << "' must be in (" << lower << ", "
            << upper << "], got " << value << exit(FatalIOError);
    }
    return value;
}

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
