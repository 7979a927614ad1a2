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

#include "boxRegion.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace particleRegions
{
    defineTypeNameAndDebug(boxRegion, 0);
    addToRunTimeSelectionTable(particleRegion, boxRegion, dictionary);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::particleRegions::boxRegion::boxRegion
(
    const dictionary& dict,
    const Time& runTime
)
:
    particleRegion(dict, runTime),
    box_(dict.get<point>("min"), dict.get<point>("max"))
{
    for (direction d = 0; d < 3; ++d)
    {
        if (!(box_.max()[d] > box_.min()[d]))
        {
            FatalIOErrorInFunction(dict)
                << "entry 'max' " << box_.max()
                << " must exceed entry 'min' " << box_.min()
                << " in every component" << exit(FatalIOError);
        }
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::particleRegions::boxRegion::inside(const point& p) const
{
    return box_.contains(p);
}


Foam::boundBox Foam::particleRegions::boxRegion::bounds() const
{
    return box_;
}


Foam::scalar Foam::particleRegions::boxRegion::volume() const
{
    return cmptProduct(box_.span());
}


// ************************************************************************* //
