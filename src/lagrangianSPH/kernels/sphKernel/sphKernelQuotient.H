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

Namespace
    Foam::sphKernels

Description
    W and F = fNum/fDen of a kernel from r^2, for the pair loops that take
    F's division into one they share with their own terms
    (sphPairTerms::reciprocals).  A kernel whose F needs no division gives
    fDen = 1 through its evaluate; the cubic spline, F = (dW/dq)/(h r),
    leaves its division to the caller.

\*---------------------------------------------------------------------------*/

#ifndef sphKernelQuotient_H
#define sphKernelQuotient_H

#include "cubicSpline.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace sphKernels
{

//- W and F = fNum/1 of any kernel (its evaluate)
template<class Kernel>
inline void evaluateQuotient
(
    const Kernel& kernel,
    const scalar r2,
    scalar& w,
    scalar& fNum,
    scalar& fDen
)
{
    kernel.evaluate(r2, w, fNum);
    fDen = 1;
}


//- The cubic spline: F's division left to the caller
inline void evaluateQuotient
(
    const cubicSpline& kernel,
    const scalar r2,
    scalar& w,
    scalar& fNum,
    scalar& fDen
)
{
    kernel.evaluateQuotient(r2, w, fNum, fDen);
}


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace sphKernels
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
