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
    Foam::transportVelocities::xsph

Description
    The paper's XSPH (Monaghan 1989): xsph_a = eps_XSPH X_a.  It weighs the
    particle's own velocity by 1 - eps_XSPH S_a, which vanishes where
    S_a >= 1/eps_XSPH: where fluid particles crowd (in a bed of grains the
    coupling scales rhoBar with eps while the particles stay, so S_a is
    about 0.855/eps) the particle stops moving with its velocity and runs
    away; see boundedXsph.

Usage
    \verbatim
    transportVelocity   xsph;
    xsph                0.5;
    \endverbatim

SourceFiles
    xsph.C

\*---------------------------------------------------------------------------*/

#ifndef transportVelocities_xsph_H
#define transportVelocities_xsph_H

#include "transportVelocity.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace transportVelocities
{

/*---------------------------------------------------------------------------*\
                    Class xsph Declaration
\*---------------------------------------------------------------------------*/

class xsph
:
    public transportVelocity
{
public:

    //- Runtime type information
    TypeName("xsph");


    // Constructors

        //- Construct from constant/sphProperties
        explicit xsph(const dictionary& sphDict);


    // Member Functions

        //- The correction from the XSPH sum X and its weight S
        virtual vector correction(const vector& X, const scalar S) const
        {
            return coeff_*X;
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace transportVelocities
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
