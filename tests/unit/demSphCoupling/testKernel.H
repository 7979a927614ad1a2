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

Description
    Test-local cubic spline kernel of the paper (alpha = 1/(pi h^3), support
    2h), so that the coupling can be tested without the SPH library.

\*---------------------------------------------------------------------------*/

#ifndef testKernel_H
#define testKernel_H

#include "scalar.H"
#include "mathematicalConstants.H"

namespace Foam
{

struct testCubicSpline
{
    scalar h;

    explicit testCubicSpline(const scalar h)
    :
        h(h)
    {}

    scalar support() const
    {
        return 2*h;
    }

    scalar W(const scalar r) const
    {
        const scalar q = r/h;
        const scalar a = 1/(constant::mathematical::pi*h*h*h);
        if (q < 1)
        {
            return a*(1 - 1.5*q*q + 0.75*q*q*q);
        }
        if (q < 2)
        {
            return a*0.25*(2 - q)*(2 - q)*(2 - q);
        }
        return 0;
    }

    //- (dW/dr)/r
    scalar F(const scalar r) const
    {
        const scalar q = r/h;
        const scalar a = 1/(constant::mathematical::pi*h*h*h*h);
        if (q < 1)
        {
            return a*(-3 + 2.25*q)/h;
        }
        if (q < 2)
        {
            return -a*0.75*(2 - q)*(2 - q)/max(r, 1e-12*h);
        }
        return 0;
    }
};

}

#endif

// ************************************************************************* //
