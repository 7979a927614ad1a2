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
    Foam::rollingResistanceModel

Description
    Run-time selectable rolling (and twisting) resistance: a torque on the
    particle of the contact against its angular velocity relative to the
    partner.  Point contacts have none of their own, so a sphere can roll
    or spin about the contact normal for ever on a flat wall; a small
    resistance stands for the finite contact area and brings packings to
    rest.  Optional (default none):
    \verbatim
    rollingModel        constantTorque;
    constantTorqueCoeffs { mu 0.005; }
    \endverbatim

SourceFiles
    rollingResistanceModel.C
    rollingResistanceModelNew.C

\*---------------------------------------------------------------------------*/

#ifndef rollingResistanceModel_H
#define rollingResistanceModel_H

#include "contactPair.H"
#include "dictionary.H"
#include "autoPtr.H"
#include "runTimeSelectionTables.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                    Class rollingResistanceModel Declaration
\*---------------------------------------------------------------------------*/

class rollingResistanceModel
{
protected:

    // Protected Data

        //- Coefficients
        const dictionary coeffDict_;


public:

    //- Runtime type information
    TypeName("rollingResistanceModel");


    // Declare run-time constructor selection table

        declareRunTimeSelectionTable
        (
            autoPtr,
            rollingResistanceModel,
            dictionary,
            (const dictionary& dict),
            (dict)
        );


    // Constructors

        //- Construct from the demProperties dictionary and the type name
        rollingResistanceModel(const dictionary& dict, const word& type);

        //- No copy construct
        rollingResistanceModel(const rollingResistanceModel&) = delete;

        //- No copy assignment
        void operator=(const rollingResistanceModel&) = delete;


    // Selectors

        //- Select by the optional 'rollingModel' entry (default none)
        static autoPtr<rollingResistanceModel> New(const dictionary& dict);


    //- Destructor
    virtual ~rollingResistanceModel() = default;


    // Member Functions

        //- Does the model give a torque at all
        virtual bool active() const = 0;

        //- Torque on the particle of the contact, given the normal force
        virtual vector torque(const contactPair& c, const scalar Fn) const = 0;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
