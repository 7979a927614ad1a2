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
    Foam::dragModel

Description
    Base class of the run-time selectable drag laws of the DEM-SPH coupling.

    A drag law gives the drag force on a sphere of diameter d in a fluid of
    density rhoF and kinematic viscosity nu, at the local fluid fraction eps
    and slip velocity Ur = u_f - v, in the form

        F_D = K(d, eps, |Ur|) Ur

    The coefficient K [kg/s] stays finite as |Ur| -> 0 (Stokes limit), so
    laws are written for K rather than for a drag coefficient C_d that
    diverges there.

    Convention for the particle Reynolds number (all laws):

        Re = eps d |u_f - v| / nu

    i.e. based on the superficial slip velocity eps|u_f - v|, as Di Felice
    (1994) defines it for his voidage function (and as CFDEMcoupling's
    DiFeliceDrag implements it); for a single sphere (eps = 1) it is the
    usual sphere Reynolds number.

    Selected by the keyword dragModel of constant/couplingProperties; the
    coefficients of a law, if any, are read from its optional
    <dragModel>Coeffs sub-dictionary:

    \verbatim
        dragModel   diFelice;       // or schillerNaumann, stokes
    \endverbatim

SourceFiles
    dragModel.C
    dragModelNew.C

\*---------------------------------------------------------------------------*/

#ifndef dragModel_H
#define dragModel_H

#include "dictionary.H"
#include "vector.H"
#include "autoPtr.H"
#include "runTimeSelectionTables.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                          Class dragModel Declaration
\*---------------------------------------------------------------------------*/

class dragModel
{
protected:

    // Protected Data

        //- Coefficients of the law (<type>Coeffs or the dictionary itself)
        const dictionary coeffs_;


public:

    //- Runtime type information
    TypeName("dragModel");


    // Declare run-time constructor selection table

        declareRunTimeSelectionTable
        (
            autoPtr,
            dragModel,
            dictionary,
            (const dictionary& dict),
            (dict)
        );


    // Constructors

        //- Construct from the coupling dictionary and the model type
        dragModel(const dictionary& dict, const word& type);

        //- No copy construct
        dragModel(const dragModel&) = delete;

        //- No copy assignment
        void operator=(const dragModel&) = delete;


    // Selectors

        //- Select from the keyword dragModel of dict
        static autoPtr<dragModel> New(const dictionary& dict);


    //- Destructor
    virtual ~dragModel() = default;


    // Member Functions

        //- Particle Reynolds number of the convention above
        static inline scalar Re
        (
            const scalar d,
            const scalar eps,
            const scalar magUr,
            const scalar nu
        )
        {
            return eps*d*magUr/nu;
        }

        //- Drag coefficient K [kg/s] of F_D = K (u_f - v)
        virtual scalar K
        (
            const scalar d,
            const scalar eps,
            const scalar magUr,
            const scalar rhoF,
            const scalar nu
        ) const = 0;

        //- Drag force F_D on the sphere for the slip Ur = u_f - v
        inline vector F
        (
            const scalar d,
            const scalar eps,
            const vector& Ur,
            const scalar rhoF,
            const scalar nu
        ) const
        {
            return K(d, eps, mag(Ur), rhoF, nu)*Ur;
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
