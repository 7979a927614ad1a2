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
    Foam::wallForces::monaghanKajtar

Description
    Kernel-based repulsive wall force after Monaghan & Kajtar (2009), for a
    wall given as a surface instead of boundary particles.

    Monaghan & Kajtar put boundary particles k, spaced dx/beta, on the
    wall; each pushes a fluid particle a with (per unit mass)
    \verbatim
        f_ak = K/beta^2 Phi(r_ak/h) r_ak/r_ak^2,
        Phi(q) = 1.77/32 (1 + 5/2 q + 2 q^2) (2 - q)^5    (q < 2)
    \endverbatim
    (the 1D Wendland C4 kernel, Phi(0) = 1.77; their boundary particles
    carry the fluid's mass and the 1/(r - spacing) refinement vanishes as
    beta grows).  Summed over a plane of such particles, beta cancels and
    the force on a particle at distance d from the wall is normal,
    \verbatim
        f(d) = 2 pi K d/dx^2 int_d^{2h} Phi(r/h)/r^2 dr
    \endverbatim
    smooth, decreasing, zero at and beyond the kernel support 2h and
    finite at contact (2 pi 1.77 K/dx^2).  It is tabulated at construction
    and interpolated.  Like Monaghan's (1994) force it does not depend on
    the fluid pressure; its range is the kernel support instead of dx/2,
    so the wall layers see a smooth force instead of a stiff 12-4 wall.
    Monaghan & Kajtar take K = g D (D the depth) for a tank at rest.

    References:
    \verbatim
        Monaghan, J.J., Kajtar, J.B. (2009). SPH particle boundary forces
        for arbitrary boundaries. Comput. Phys. Commun. 180, 1811-1820.
    \endverbatim

Usage
    In constant/sphProperties:
    \verbatim
    wallForce
    {
        type    monaghanKajtar;
        K       1.96;           // optional, default maxVelocity^2
        h       0.026;          // optional, default the fluid's h
        corners sum;            // optional, see sphWallForce
    }
    \endverbatim

SourceFiles
    monaghanKajtarWallForce.C

\*---------------------------------------------------------------------------*/

#ifndef monaghanKajtarWallForce_H
#define monaghanKajtarWallForce_H

#include "sphWallForce.H"
#include "scalarList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace wallForces
{

/*---------------------------------------------------------------------------*\
                       Class monaghanKajtar Declaration
\*---------------------------------------------------------------------------*/

class monaghanKajtar final
:
    public sphWallForce
{
    // Private Data

        //- Strength
        scalar K_;

        //- Kernel length (support 2 h)
        scalar h_;

        //- Table of f on a uniform grid of d in [0, 2h]
        scalarList table_;

        //- Number of intervals / (2 h)
        scalar invStep_;


    // Private Member Functions

        //- Monaghan-Kajtar kernel Phi(q)
        static scalar Phi(const scalar q);


public:

    //- Runtime type information
    TypeName("monaghanKajtar");


    // Constructors

        //- Construct from the 'wallForce' sub-dictionary
        monaghanKajtar
        (
            const dictionary& dict,
            const scalar dx,
            const scalar h,
            const scalar defaultD
        );


    //- Destructor
    virtual ~monaghanKajtar() = default;


    // Member Functions

        //- Range: the kernel support
        virtual scalar range() const
        {
            return 2*h_;
        }

        //- Magnitude of the force per unit mass at distance r (along n)
        virtual scalar f(const scalar r) const
        {
            const scalar s = max(r, scalar(0))*invStep_;
            const label i = label(s);
            if (i >= table_.size() - 1)
            {
                return 0;
            }
            const scalar w = s - i;
            return (1 - w)*table_[i] + w*table_[i + 1];
        }

        //- One-line description for the log
        virtual void writeInfo(Ostream& os) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace wallForces
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
