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
    Foam::transportVelocity

Description
    Abstract base of the particles' transport velocity: a particle drifts
    with u_a + xsph_a, where the correction xsph_a comes from the XSPH sum
    of the density sweep (Monaghan 1989):
    \verbatim
        X_a = sum_b m_b/rhoHat_ab (u_b - u_a) W_ab
        S_a = sum_b m_b/rhoHat_ab W_ab,   rhoHat_ab = (rhoBar_a + rhoBar_b)/2
    \endverbatim
    Selected by the word 'transportVelocity' of constant/sphProperties
    (default boundedXsph).  With continuityWithDrift the continuity sum
    takes the drift u + xsph of the first half step instead of u (the
    paper's form lets the density part from the particle spacing wherever
    the drift differs from u).

Usage
    \verbatim
    transportVelocity   boundedXsph;    // none | xsph | boundedXsph
    xsph                0.5;            // eps_XSPH in [0, 1]
    xsphContinuity      false;          // continuity with u + xsph
    \endverbatim

SourceFiles
    transportVelocity.C

\*---------------------------------------------------------------------------*/

#ifndef transportVelocity_H
#define transportVelocity_H

#include "dictionary.H"
#include "vector.H"
#include "autoPtr.H"
#include "runTimeSelectionTables.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                      Class transportVelocity Declaration
\*---------------------------------------------------------------------------*/

class transportVelocity
{
protected:

    // Protected Data

        //- The coefficient eps_XSPH
        scalar coeff_;

        //- Continuity with the drift velocity
        bool continuityWithDrift_;


public:

    //- Runtime type information
    TypeName("transportVelocity");


    // Declare run-time constructor selection table

        declareRunTimeSelectionTable
        (
            autoPtr,
            transportVelocity,
            dictionary,
            (const dictionary& sphDict),
            (sphDict)
        );


    // Constructors

        //- Construct from constant/sphProperties
        explicit transportVelocity(const dictionary& sphDict);


    // Selectors

        //- Select by the word 'transportVelocity' of sphDict
        static autoPtr<transportVelocity> New(const dictionary& sphDict);


    //- Destructor
    virtual ~transportVelocity() = default;


    // Member Functions

        //- The coefficient eps_XSPH
        scalar coeff() const
        {
            return coeff_;
        }

        //- Does the continuity take the drift velocity u + xsph?
        bool continuityWithDrift() const
        {
            return continuityWithDrift_;
        }

        //- The correction xsph_a from the sum X_a and the weight S_a
        virtual vector correction(const vector& X, const scalar S) const
            = 0;

        //- Write the model and its settings
        void writeInfo(Ostream& os) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
