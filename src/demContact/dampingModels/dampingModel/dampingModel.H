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
    Foam::dampingModel

Description
    Run-time selectable normal damping: the dissipative part of the normal
    force, F_d (positive repulsive), added to the elastic part of the
    normalContactModel.  The total normal force max(F_e + F_d, 0) never
    attracts.

    The user gives the restitution coefficient e of each material pair;
    alpha(e) maps it to the model's coefficient, consistently with the
    normal law and the mass convention of contactPair (reduced mass m*), by
    integrating a normal impact in units m* = v = 1 and solving
    e(alpha) = e by bisection.  The restitution of these laws does not
    depend on the impact velocity, the masses or the moduli (the equation
    of the impact has no other parameter once scaled), so one value per e
    serves every pair.

    \verbatim
    dampingModel    tsuji;
    \endverbatim

SourceFiles
    dampingModel.C
    dampingModelNew.C

\*---------------------------------------------------------------------------*/

#ifndef dampingModel_H
#define dampingModel_H

#include "normalContactModel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                         Class dampingModel Declaration
\*---------------------------------------------------------------------------*/

class dampingModel
{
protected:

    // Protected Data

        //- Coefficients
        const dictionary coeffDict_;


public:

    //- Runtime type information
    TypeName("dampingModel");


    // Declare run-time constructor selection table

        declareRunTimeSelectionTable
        (
            autoPtr,
            dampingModel,
            dictionary,
            (const dictionary& dict),
            (dict)
        );


    // Constructors

        //- Construct from the demProperties dictionary and the type name
        dampingModel(const dictionary& dict, const word& type);

        //- No copy construct
        dampingModel(const dampingModel&) = delete;

        //- No copy assignment
        void operator=(const dampingModel&) = delete;


    // Selectors

        //- Select by the 'dampingModel' entry
        static autoPtr<dampingModel> New(const dictionary& dict);


    //- Destructor
    virtual ~dampingModel() = default;


    // Member Functions

        //- Damping force along the normal (> 0 repulsive), given the
        //  elastic force Fe of the same contact
        virtual scalar force(const contactPair& c, const scalar Fe) const = 0;

        //- The coefficient alpha that gives restitution e with this
        //  normal law (numerical inversion of unitImpact)
        virtual scalar alpha
        (
            const scalar e,
            const normalContactModel& normal
        ) const;

        //- Integrate a normal impact with m* = 1, R* = 1, E* = 3/4 (so
        //  Hertz K = 1) at unit speed with coefficient alpha (RK4, nSteps
        //  per elastic contact time); return the restitution and the
        //  contact duration
        void unitImpact
        (
            const normalContactModel& normal,
            const scalar alpha,
            scalar& e,
            scalar& duration,
            const label nSteps = 4000
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
