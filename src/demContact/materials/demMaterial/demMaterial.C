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

#include "demMaterial.H"
#include "checkKeywords.H"
#include "mathematicalConstants.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::demMaterial::demMaterial()
:
    name_(),
    E_(0),
    nu_(0),
    e_(1),
    mu_(0),
    rho_(0)
{}


Foam::demMaterial::demMaterial(const word& name, const dictionary& dict)
:
    name_(name),
    E_(dict.get<scalar>("E")),
    nu_(dict.get<scalar>("nu")),
    e_(dict.get<scalar>("e")),
    mu_(dict.get<scalar>("mu")),
    rho_(dict.lookupOrDefault<scalar>("rho", 0))
{
    checkKeywords
    (
        dict, "materials/" + name_, wordList({"E", "nu", "e", "mu", "rho"})
    );

    auto check = [&](const bool ok, const char* key, const char* rule,
        const scalar value)
    {
        if (!ok)
        {
            FatalIOErrorInFunction(dict)
                << "material '" << name_ << "': entry '" << key
                << "' must be " << rule << ", got " << value << nl
                << exit(FatalIOError);
        }
    };
    check(E_ > 0, "E", "> 0", E_);
    check(nu_ > -1 && nu_ < 0.5, "nu", "in (-1, 0.5)", nu_);
    check(e_ > 0 && e_ <= 1, "e", "in (0, 1]", e_);
    check(mu_ >= 0, "mu", ">= 0", mu_);
    check(rho_ >= 0, "rho", ">= 0", rho_);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::demMaterial::rayleighTime(const scalar R) const
{
    return
        constant::mathematical::pi*R*sqrt(rho_/G())
       /(0.1631*nu_ + 0.8766);
}


// ************************************************************************* //
