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
    Foam::normalContactModels::hertz

Description
    Hertz normal contact of elastic spheres:
    \verbatim
        F_e = K delta^(3/2),    K = 4/3 E* sqrt(R*)

        1/E* = (1 - nu1^2)/E1 + (1 - nu2^2)/E2

        t_c = 2.868 (m*^2/(R* E*^2 v))^(1/5)   (elastic impact at speed v)
    \endverbatim
    Reference: Johnson, Contact Mechanics (1985), sections 4.2 and 11.4.

SourceFiles
    hertz.C

\*---------------------------------------------------------------------------*/

#ifndef normalContactModels_hertz_H
#define normalContactModels_hertz_H

#include "normalContactModel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace normalContactModels
{

/*---------------------------------------------------------------------------*\
                            Class hertz Declaration
\*---------------------------------------------------------------------------*/

class hertz
:
    public normalContactModel
{
public:

    //- Runtime type information
    TypeName("hertz");


    // Constructors

        //- Construct from the demProperties dictionary
        explicit hertz(const dictionary& dict);


    //- Destructor
    virtual ~hertz() = default;


    // Member Functions

        //- Elastic force K delta^1.5
        virtual scalar force(const contactPair& c) const
        {
            return (4.0/3.0)*c.Estar*sqrt(c.Rstar*c.delta)*c.delta;
        }

        //- Hertz contact duration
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
