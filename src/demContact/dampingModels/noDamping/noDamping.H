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
    Foam::dampingModels::noDamping

Description
    No normal damping (elastic contacts, restitution 1):
    \verbatim
    dampingModel    none;
    \endverbatim

SourceFiles
    noDamping.C

\*---------------------------------------------------------------------------*/

#ifndef dampingModels_noDamping_H
#define dampingModels_noDamping_H

#include "dampingModel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace dampingModels
{

/*---------------------------------------------------------------------------*\
                          Class noDamping Declaration
\*---------------------------------------------------------------------------*/

class noDamping
:
    public dampingModel
{
public:

    //- Runtime type information
    TypeName("none");


    // Constructors

        //- Construct from the demProperties dictionary
        explicit noDamping(const dictionary& dict);


    //- Destructor
    virtual ~noDamping() = default;


    // Member Functions

        //- Zero
        virtual scalar force(const contactPair&, const scalar) const
        {
            return 0;
        }

        //- Zero (a restitution below 1 cannot be honoured: warns)
        virtual scalar alpha
        (
            const scalar e,
            const normalContactModel& normal
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace dampingModels
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
