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
    Foam::tangentialContactModels::mindlin

Description
    Tangential spring with the no-slip Mindlin stiffness, limited by
    Coulomb friction (spring-slider), with optional viscous damping in the
    manner of Tsuji et al. (1992):
    \verbatim
        k_t = 8 G* sqrt(R* delta),   1/G* = (2 - nu1)/G1 + (2 - nu2)/G2

        xi  <- xi rotated into the current tangent plane + ds_t
        F_t  = -k_t xi - eta_t v_t,  eta_t = alpha sqrt(m* k_t)
        |F_t| <= mu |F_n|: if exceeded, F_t = mu |F_n| F_t/|F_t| and the
                          spring is reset to xi = -F_t/k_t (sliding)
    \endverbatim
    xi, the elastic tangential displacement, is the history of the contact.
    The law is odd in (normal, vRel, dsRel, xi), so the two particles of a
    pair see exactly opposite forces.

    \verbatim
    tangentialModel mindlin;
    mindlinCoeffs   { damping yes; }     // default yes
    \endverbatim

    References:
    \verbatim
        Mindlin, R.D., Deresiewicz, H. (1953). Elastic spheres in contact
        under varying oblique forces. J. Appl. Mech. 20, 327-344.
        Di Renzo, A., Di Maio, F.P. (2004). Comparison of contact-force
        models for the simulation of collisions in DEM-based granular flow
        codes. Chem. Eng. Sci. 59, 525-541.
    \endverbatim

SourceFiles
    mindlin.C

\*---------------------------------------------------------------------------*/

#ifndef tangentialContactModels_mindlin_H
#define tangentialContactModels_mindlin_H

#include "tangentialContactModel.H"
#include "Switch.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace tangentialContactModels
{

/*---------------------------------------------------------------------------*\
                           Class mindlin Declaration
\*---------------------------------------------------------------------------*/

class mindlin
:
    public tangentialContactModel
{
    // Private Data

        //- Viscous tangential damping on/off
        const Switch damping_;


public:

    //- Runtime type information
    TypeName("mindlin");


    // Constructors

        //- Construct from the demProperties dictionary
        explicit mindlin(const dictionary& dict);


    //- Destructor
    virtual ~mindlin() = default;


    // Member Functions

        //- Spring-slider force; updates xi
        virtual vector force
        (
            const contactPair& c,
            const scalar Fn,
            vector& xi
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace tangentialContactModels
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
