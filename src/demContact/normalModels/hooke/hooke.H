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
    Foam::normalContactModels::hooke

Description
    Linear spring normal contact, F_e = k delta, with a constant stiffness
    k given in the coefficients (the classical Cundall-Strack law):
    \verbatim
    normalModel     hooke;
    hookeCoeffs     { stiffness 1e4; }   // N/m
    \endverbatim
    Contact duration pi sqrt(m* / k) (elastic).

SourceFiles
    hooke.C

\*---------------------------------------------------------------------------*/

#ifndef normalContactModels_hooke_H
#define normalContactModels_hooke_H

#include "normalContactModel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace normalContactModels
{

/*---------------------------------------------------------------------------*\
                            Class hooke Declaration
\*---------------------------------------------------------------------------*/

class hooke
:
    public normalContactModel
{
    // Private Data

        //- Spring stiffness [N/m]
        const scalar k_;


public:

    //- Runtime type information
    TypeName("hooke");


    // Constructors

        //- Construct from the demProperties dictionary
        explicit hooke(const dictionary& dict);


    //- Destructor
    virtual ~hooke() = default;


    // Member Functions

        //- Elastic force k delta
        virtual scalar force(const contactPair& c) const
        {
            return k_*c.delta;
        }

        //- pi sqrt(m* / k)
        virtual scalar contactTime
        (
            const scalar Rstar,
            const scalar mstar,
            const scalar Estar,
            const scalar v
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace normalContactModels
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
