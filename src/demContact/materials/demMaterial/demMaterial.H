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

Class
    Foam::demMaterial

Description
    Contact material of grains and walls: Young's modulus E, Poisson's
    ratio nu, restitution coefficient e, friction coefficient mu and
    density rho (grains only; walls may leave it out).

    \verbatim
    materials
    {
        glass   { E 1e8;   nu 0.2; e 0.9; mu 0.2; rho 2500; }
        steel   { E 2e11;  nu 0.3; e 0.9; mu 0.2; }
    }
    \endverbatim

SourceFiles
    demMaterial.C

\*---------------------------------------------------------------------------*/

#ifndef demMaterial_H
#define demMaterial_H

#include "dictionary.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                         Class demMaterial Declaration
\*---------------------------------------------------------------------------*/

class demMaterial
{
    // Private Data

        word name_;
        scalar E_;
        scalar nu_;
        scalar e_;
        scalar mu_;
        scalar rho_;


public:

    // Constructors

        //- Construct null
        demMaterial();

        //- Construct from the material's dictionary (checks the values)
        demMaterial(const word& name, const dictionary& dict);


    // Member Functions

        const word& name() const { return name_; }

        //- Young's modulus [Pa]
        scalar E() const { return E_; }

        //- Poisson's ratio
        scalar nu() const { return nu_; }

        //- Restitution coefficient
        scalar e() const { return e_; }

        //- Friction coefficient
        scalar mu() const { return mu_; }

        //- Density [kg/m3] (0 if not given)
        scalar rho() const { return rho_; }

        //- Shear modulus E/(2(1 + nu))
        scalar G() const { return E_/(2*(1 + nu_)); }

        //- Rayleigh wave time of a sphere of radius R:
        //  pi R sqrt(rho/G)/(0.1631 nu + 0.8766)
        scalar rayleighTime(const scalar R) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
