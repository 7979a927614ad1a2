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
    One work buffer per OpenMP thread: threadBuffers(buffers) sizes the
    list for the threads a parallel region may use and returns their
    number.  The buffers keep their storage between calls, so a time loop
    that fills them allocates only while they grow.

SourceFiles
    threadBuffers.H

\*---------------------------------------------------------------------------*/

#ifndef threadBuffers_H
#define threadBuffers_H

#include "DynamicList.H"
#ifdef _OPENMP
#include <omp.h>
#endif

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

//- Size buffers for the threads of a parallel region (at least one each)
//  \return the number of threads
template<class Type>
inline label threadBuffers(List<DynamicList<Type>>& buffers)
{
    label nThreads = 1;
    #ifdef _OPENMP
    nThreads = omp_get_max_threads();
    #endif
    if (buffers.size() < nThreads)
    {
        buffers.setSize(nThreads);
    }
    return nThreads;
}

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
