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

Function
    Foam::gatherList

Description
    Keep the entries of 'order' (blocks of 'stride' entries) of a list in
    that order: the reordering and the removal of the grains' fields.

SourceFiles
    gatherList.H

\*---------------------------------------------------------------------------*/

#ifndef gatherList_H
#define gatherList_H

#include "List.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

//- f becomes (f[order[0]], f[order[1]], ...), blocks of stride entries
template<class ListType>
void gatherList
(
    ListType& f,
    const labelUList& order,
    const label stride = 1
)
{
    typedef typename ListType::value_type T;
    List<T> tmp(order.size()*stride);
    forAll(order, k)
    {
        for (label s = 0; s < stride; ++s)
        {
            tmp[k*stride + s] = f[order[k]*stride + s];
        }
    }
    f.setSize(tmp.size());
    forAll(tmp, i)
    {
        f[i] = tmp[i];
    }
}

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
