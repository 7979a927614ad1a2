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
    Foam::dampingModels::tsuji

Description
    Viscous normal damping of Tsuji, Tanaka and Ishida (1992), written with
    the secant stiffness of the normal law so that it applies to Hertz and
    to linear springs alike:
    \verbatim
        F_d = -eta v_n,     eta = alpha sqrt(m* F_e/delta)

        Hertz (F_e = K delta^1.5):  eta = alpha sqrt(m* K) delta^(1/4)
        linear (F_e = k delta):     eta = alpha sqrt(m* k)  (alpha = 2 zeta)
    \endverbatim
    m* is the reduced mass of the pair (the particle mass against a
    wall).  alpha follows from the restitution coefficient through
    dampingModel::alpha (e = 0.9: alpha = 0.0766, e = 0.5: alpha = 0.571
    with Hertz), not from Tsuji's table, which uses another mass
    convention.

    Reference:
    \verbatim
        Tsuji, Y., Tanaka, T., Ishida, T. (1992). Lagrangian numerical
        simulation of plug flow of cohesionless particles in a horizontal
        pipe. Powder Technology 71, 239-250.
    \endverbatim

SourceFiles
    tsuji.C

\*---------------------------------------------------------------------------*/

#ifndef dampingModels_tsuji_H
#define dampingModels_tsuji_H

#include "dampingModel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace dampingModels
{

/*---------------------------------------------------------------------------*\
                            Class tsuji Declaration
\*---------------------------------------------------------------------------*/

class tsuji
:
    public dampingModel
{
public:

    //- Runtime type information
    TypeName("tsuji");


    // Constructors

        //- Construct from the demProperties dictionary
        explicit tsuji(const dictionary& dict);


    //- Destructor
    virtual ~tsuji() = default;


    // Member Functions

        //- -alpha sqrt(m* F_e/delta) v_n
        virtual scalar force(const contactPair& c, const scalar Fe) const
        {
            return
                c.delta > 0
              ? -c.alpha*sqrt(c.mstar*Fe/c.delta)*c.vn()
              : 0;
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace dampingModels
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
