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

\*---------------------------------------------------------------------------*/

#include "kernelCutFraction.H"
#include "mathematicalConstants.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

template<class Kernel>
Foam::kernelCutFraction::kernelCutFraction
(
    const Kernel& kernel,
    const label nTable
)
:
    support_(kernel.support()),
    invStep_(nTable/kernel.support()),
    gamma_(nTable + 1, Zero)
{
    const scalar step = support_/nTable;

    // Area integral A(z) = 2 pi int_z^R W(r) r dr, from R inwards
    scalarList A(nTable + 1, Zero);
    scalar g1 = 0;
    for (label k = nTable - 1; k >= 0; --k)
    {
        const scalar g0 =
            constant::mathematical::twoPi*kernel.W(k*step)*k*step;
        A[k] = A[k + 1] + 0.5*step*(g0 + g1);
        g1 = g0;
    }

    // gamma(d) = int_d^R A(z) dz, from R inwards
    for (label k = nTable - 1; k >= 0; --k)
    {
        gamma_[k] = gamma_[k + 1] + 0.5*step*(A[k] + A[k + 1]);
    }

    const scalar scale = 0.5/gamma_[0];
    for (scalar& g : gamma_)
    {
        g *= scale;
    }
}


// ************************************************************************* //
