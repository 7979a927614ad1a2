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
    Foam::normalContactModel

Description
    Run-time selectable elastic normal contact law: the repulsive force of
    an overlap, F_e(delta) >= 0.  Damping is a separate family
    (dampingModel) and friction another (tangentialContactModel).

    Selected in constant/demProperties by
    \verbatim
    normalModel     hertz;
    hertzCoeffs     { }         // optional
    \endverbatim

SourceFiles
    normalContactModel.C
    normalContactModelNew.C

\*---------------------------------------------------------------------------*/

#ifndef normalContactModel_H
#define normalContactModel_H

#include "contactPair.H"
#include "dictionary.H"
#include "autoPtr.H"
#include "runTimeSelectionTables.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                     Class normalContactModel Declaration
\*---------------------------------------------------------------------------*/

class normalContactModel
{
protected:

    // Protected Data

        //- Coefficients (the <type>Coeffs sub-dictionary, or the dictionary)
        const dictionary coeffDict_;


public:

    //- Runtime type information
    TypeName("normalContactModel");


    // Declare run-time constructor selection table

        declareRunTimeSelectionTable
        (
            autoPtr,
            normalContactModel,
            dictionary,
            (const dictionary& dict),
            (dict)
        );


    // Constructors

        //- Construct from the demProperties dictionary and the type name
        normalContactModel(const dictionary& dict, const word& type);

        //- No copy construct
        normalContactModel(const normalContactModel&) = delete;

        //- No copy assignment
        void operator=(const normalContactModel&) = delete;


    // Selectors

        //- Select by the 'normalModel' entry
        static autoPtr<normalContactModel> New(const dictionary& dict);


    //- Destructor
    virtual ~normalContactModel() = default;


    // Member Functions

        //- Coefficients
        const dictionary& coeffDict() const
        {
            return coeffDict_;
        }

        //- Elastic normal force magnitude of the contact (>= 0)
        virtual scalar force(const contactPair& c) const = 0;

        //- Duration of an elastic impact at normal velocity v (the time
        //  step is a fraction of it)
        virtual scalar contactTime
        (
            const scalar Rstar,
            const scalar mstar,
            const scalar Estar,
            const scalar v
        ) const = 0;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
