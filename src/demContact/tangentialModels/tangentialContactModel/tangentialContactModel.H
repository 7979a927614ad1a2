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
    Foam::tangentialContactModel

Description
    Run-time selectable tangential (friction) contact law.  A law may keep
    a history vector per contact (the tangential spring displacement),
    which the cloud stores per contact and hands back at every step.

    \verbatim
    tangentialModel mindlin;
    mindlinCoeffs   { damping yes; }
    \endverbatim

SourceFiles
    tangentialContactModel.C
    tangentialContactModelNew.C

\*---------------------------------------------------------------------------*/

#ifndef tangentialContactModel_H
#define tangentialContactModel_H

#include "contactPair.H"
#include "dictionary.H"
#include "autoPtr.H"
#include "runTimeSelectionTables.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                    Class tangentialContactModel Declaration
\*---------------------------------------------------------------------------*/

class tangentialContactModel
{
protected:

    // Protected Data

        //- Coefficients
        const dictionary coeffDict_;


public:

    //- Runtime type information
    TypeName("tangentialContactModel");


    // Declare run-time constructor selection table

        declareRunTimeSelectionTable
        (
            autoPtr,
            tangentialContactModel,
            dictionary,
            (const dictionary& dict),
            (dict)
        );


    // Constructors

        //- Construct from the demProperties dictionary and the type name
        tangentialContactModel(const dictionary& dict, const word& type);

        //- No copy construct
        tangentialContactModel(const tangentialContactModel&) = delete;

        //- No copy assignment
        void operator=(const tangentialContactModel&) = delete;


    // Selectors

        //- Select by the 'tangentialModel' entry
        static autoPtr<tangentialContactModel> New(const dictionary& dict);


    //- Destructor
    virtual ~tangentialContactModel() = default;


    // Member Functions

        //- Tangential force on the particle of the contact, given the
        //  normal force magnitude Fn; updates the history xi of the
        //  contact (zero at a new contact)
        virtual vector force
        (
            const contactPair& c,
            const scalar Fn,
            vector& xi
        ) const = 0;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
