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
    Foam::sphKernels::wendlandC2

Description
    The Wendland C2 kernel, 3D, support 2h:
    \verbatim
        W(q) = alpha_D (1 - q/2)^4 (2q + 1)   0 <= q < 2,  0 beyond
        q = r/h,  alpha_D = 21/(16 pi h^3)
    \endverbatim
    Its gradient needs no division: (dW/dr)/r = -5 alpha_D (1 - q/2)^3/h^2.

    References:
    \verbatim
        Wendland, H. (1995). Piecewise polynomial, positive definite and
        compactly supported radial functions of minimal degree.
        Adv. Comput. Math. 4, 389-396.
    \endverbatim

Usage
    \verbatim
    kernel  wendlandC2;
    \endverbatim

SourceFiles
    wendlandC2.C

\*---------------------------------------------------------------------------*/

#ifndef sphKernels_wendlandC2_H
#define sphKernels_wendlandC2_H

#include "sphKernel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace sphKernels
{

/*---------------------------------------------------------------------------*\
                         Class wendlandC2 Declaration
\*---------------------------------------------------------------------------*/

class wendlandC2 final
:
    public sphKernel
{
    // Private Data

        //- alpha_D = 21/(16 pi h^3)
        const scalar alpha_;

        //- -5 alpha_D/h^2
        const scalar fCoeff_;


public:

    //- Runtime type information
    TypeName("wendlandC2");


    // Constructors

        //- Construct from the fluid dictionary and the smoothing length
        wendlandC2(const dictionary& dict, const scalar h);


    //- Destructor
    virtual ~wendlandC2() = default;


    // Member Functions

        //- Support radius in units of h
        virtual scalar supportFactor() const
        {
            return 2;
        }

        //- Kernel value
        virtual scalar W(const scalar r) const
        {
            const scalar q = r*invH_;
            const scalar t = max(1 - 0.5*q, scalar(0));
            const scalar t2 = t*t;
            return alpha_*t2*t2*(2*q + 1);
        }

        //- dW/dr
        virtual scalar dWdr(const scalar r) const
        {
            return F(r)*r;
        }

        //- (dW/dr)/r
        virtual scalar F(const scalar r) const
        {
            const scalar t = max(1 - 0.5*r*invH_, scalar(0));
            return fCoeff_*t*t*t;
        }

        //- Branch-free W and F from r^2, for the pair loops
        inline void evaluate(const scalar r2, scalar& w, scalar& f) const
        {
            const scalar q = std::sqrt(r2)*invH_;
            const scalar t = max(1 - 0.5*q, scalar(0));
            const scalar t3 = t*t*t;
            w = alpha_*t3*t*(2*q + 1);
            f = fCoeff_*t3;
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace sphKernels
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
