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
    Foam::checkKeywords

Description
    Stops with a fatal IO error that names the dictionary, the unknown
    keyword and the valid ones when a dictionary of optional settings holds
    an entry that is not one of them.  Optional settings are read with
    defaults, so a misspelt keyword (timeStep { cfl 0.1; } for CFL) would
    otherwise be ignored without a word.  checkModelCoeffs does the same
    for the coefficient dictionary <type>Coeffs of a selected model.

SourceFiles
    checkKeywords.C

\*---------------------------------------------------------------------------*/

#ifndef checkKeywords_H
#define checkKeywords_H

#include "dictionary.H"
#include "wordList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

//- Fatal IO error if dict has a keyword that is not in valid; context is
//  the name the user wrote the dictionary under (e.g. "timeStep")
void checkKeywords
(
    const dictionary& dict,
    const word& context,
    const wordList& valid
);

//- The same for the optional coefficients <modelType>Coeffs of a model
//  selected in dict, when dict has them
void checkModelCoeffs
(
    const dictionary& dict,
    const word& modelType,
    const wordList& valid
);

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
