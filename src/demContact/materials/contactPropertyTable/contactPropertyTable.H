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
    Foam::contactPropertyTable

Description
    Contact properties of every pair of materials, derived from the two
    materials:
    \verbatim
        1/E* = (1 - nu1^2)/E1 + (1 - nu2^2)/E2
        1/G* = (2 - nu1)/G1 + (2 - nu2)/G2,     G = E/(2(1 + nu))
        e    = (e1 + e2)/2,   mu = (mu1 + mu2)/2  (unless given below)
        alpha = damping coefficient giving e (dampingModel::alpha)
    \endverbatim
    Restitution and friction of a pair may be given explicitly:
    \verbatim
    interactions
    {
        glassOnSteel { materials (glass steel); e 0.8; mu 0.3; }
    }
    \endverbatim

SourceFiles
    contactPropertyTable.C

\*---------------------------------------------------------------------------*/

#ifndef contactPropertyTable_H
#define contactPropertyTable_H

#include "demMaterial.H"
#include "dampingModel.H"
#include "List.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                    Class contactPropertyTable Declaration
\*---------------------------------------------------------------------------*/

class contactPropertyTable
{
public:

    //- Properties of one material pair
    struct pairProperties
    {
        scalar Estar;
        scalar Gstar;
        scalar e;
        scalar mu;
        scalar alpha;
    };


private:

    // Private Data

        //- Number of materials
        label n_;

        //- n x n table, row major
        List<pairProperties> table_;


public:

    // Constructors

        //- Construct from the materials and the optional 'interactions'
        //  dictionary of dict; alpha from the damping and normal models
        contactPropertyTable
        (
            const UList<demMaterial>& materials,
            const dictionary& dict,
            const normalContactModel& normal,
            const dampingModel& damping
        );


    // Member Functions

        //- Number of materials
        label size() const
        {
            return n_;
        }

        //- Properties of the pair (i, j) (symmetric)
        const pairProperties& operator()(const label i, const label j) const
        {
            return table_[i*n_ + j];
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
