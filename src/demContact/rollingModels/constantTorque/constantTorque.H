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
    Foam::rollingResistanceModels::constantTorque

Description
    Constant directional torque against the relative rotation (rolling
    and twisting), of magnitude mu_r R* |F_n| (Zhou et al. 1999; model A of
    Ai et al. 2011), limited so that it stops the relative rotation within
    a step rather than reversing it:
    \verbatim
        M = -min(mu_r R* |F_n|, I* |w|/dt) w/|w|,   w = omega_rel
    \endverbatim
    \verbatim
    rollingModel        constantTorque;
    constantTorqueCoeffs { mu 0.005; }   // rolling friction coefficient
    \endverbatim

    References:
    \verbatim
        Zhou, Y.C., Wright, B.D., Yang, R.Y., Xu, B.H., Yu, A.B. (1999).
        Rolling friction in the dynamic simulation of sandpile formation.
        Physica A 269, 536-553.
        Ai, J., Chen, J.-F., Rotter, J.M., Ooi, J.Y. (2011). Assessment of
        rolling resistance models in discrete element simulations.
        Powder Technology 206, 269-282.
    \endverbatim

SourceFiles
    constantTorque.C

\*---------------------------------------------------------------------------*/

#ifndef rollingResistanceModels_constantTorque_H
#define rollingResistanceModels_constantTorque_H

#include "rollingResistanceModel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace rollingResistanceModels
{

/*---------------------------------------------------------------------------*\
                        Class constantTorque Declaration
\*---------------------------------------------------------------------------*/

class constantTorque
:
    public rollingResistanceModel
{
    // Private Data

        //- Rolling friction coefficient
        const scalar mu_;


public:

    //- Runtime type information
    TypeName("constantTorque");


    // Constructors

        //- Construct from the demProperties dictionary
        explicit constantTorque(const dictionary& dict);


    //- Destructor
    virtual ~constantTorque() = default;


    // Member Functions

        virtual bool active() const
        {
            return true;
        }

        //- Torque against the relative rotation
        virtual vector torque(const contactPair& c, const scalar Fn) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace rollingResistanceModels
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
