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

InNamespace
    Foam

Description
    permuteList(f, order, n, stride): the field f gathered in the order
    order[0..n) of its particles, stride entries a particle, and shrunk to
    n particles: how a cloud follows the reordering of a sortedCellList
    rebuild (which may also drop particles).

SourceFiles
    permuteList.H

\*---------------------------------------------------------------------------*/

#ifndef permuteList_H
#define permuteList_H

#include "List.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

//- Gather f by order[0..n) (stride entries per particle) through a
//  temporary: rebuilds are rare next to steps
template<class Type>
void permuteList
(
    List<Type>& f,
    const labelUList& order,
    const label n,
    const label stride,
    const bool parallel
)
{
    List<Type> tmp(n*stride);

    #pragma omp parallel for schedule(static) if(parallel)
    for (label k = 0; k < n; ++k)
    {
        const label from = order[k]*stride;
        for (label s = 0; s < stride; ++s)
        {
            tmp[k*stride + s] = f[from + s];
        }
    }
    f.transfer(tmp);
}

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
