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

#include "monaghanWallForce.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace wallForces
{
    defineTypeNameAndDebug(monaghan, 0);
    addToRunTimeSelectionTable(sphWallForce, monaghan, dictionary);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::wallForces::monaghan::monaghan
(
    const dictionary& dict,
    const scalar dx,
    const scalar h,
    const scalar defaultD
)
:
    sphWallForce(dict, dx, h, defaultD),
    D_(coeffs_.lookupOrDefault<scalar>("D", defaultD)),
    r0_(coeffs_.lookupOrDefault<scalar>("r0", 0.5*dx)),
    p1_(coeffs_.lookupOrDefault<scalar>("p1", 12)),
    p2_(coeffs_.lookupOrDefault<scalar>("p2", 4))
{
    if (!(D_ > 0))
    {
        FatalIOErrorInFunction(coeffs_)
            << "entry 'D' must be > 0, got " << D_ << exit(FatalIOError);
    }
    if (!(r0_ > 0))
    {
        FatalIOErrorInFunction(coeffs_)
            << "entry 'r0' must be > 0, got " << r0_ << exit(FatalIOError);
    }
    if (!(p1_ > p2_) || !(p2_ > 0))
    {
        FatalIOErrorInFunction(coeffs_)
            << "entries 'p1' and 'p2' need p1 > p2 > 0, got p1 = " << p1_
            << ", p2 = " << p2_ << exit(FatalIOError);
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::wallForces::monaghan::writeInfo(Ostream& os) const
{
    os  << type() << " D " << D_ << ", r0 " << r0_ << ", p1 " << p1_
        << ", p2 " << p2_ << ", corners " << cornerModelNames[corners_];
}


// ************************************************************************* //
