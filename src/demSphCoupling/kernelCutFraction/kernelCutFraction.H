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
    Foam::kernelCutFraction

Description
    The fraction of a kernel's volume that a plane at distance d from its
    centre cuts off (the part beyond the plane),

    \f[
        \gamma(d) = \int_{z > d} W(|x|) \, dV
                  = \int_d^R 2 \pi \int_z^R W(r) \, r \, dr \, dz ,
    \f]

    R the kernel support: 1/2 at d = 0, 0 at d >= R.  A grain whose kernel
    a wall cuts at distance d can hold at most 1 - gamma(d) of fluid in its
    Shepard sum, however deep it is immersed (see grainFluidForce).

    Tabulated once by the trapezoidal rule on nTable intervals, for any
    kernel with scalar W(r) const and scalar support() const, and scaled so
    that gamma(0) = 1/2 exactly (the quadrature error of the kernel's
    normalisation, 1e-7 at the default table size, is not passed on).
    Lookup is linear interpolation: no allocation, thread-safe.

SourceFiles
    kernelCutFraction.C
    kernelCutFractionTemplates.C

\*---------------------------------------------------------------------------*/

#ifndef kernelCutFraction_H
#define kernelCutFraction_H

#include "scalarList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                      Class kernelCutFraction Declaration
\*---------------------------------------------------------------------------*/

class kernelCutFraction
{
    // Private Data

        //- Kernel support R
        scalar support_;

        //- nTable/R
        scalar invStep_;

        //- gamma at d = k R/nTable, k = 0 .. nTable
        scalarList gamma_;


public:

    // Constructors

        //- Construct empty: gamma = 0 everywhere (no kernel yet)
        kernelCutFraction();

        //- Tabulate for a kernel
        template<class Kernel>
        explicit kernelCutFraction(const Kernel& kernel, const label nTable = 2000);


    // Member Functions

        //- Kernel support the table was made for (0 when empty)
        scalar support() const
        {
            return support_;
        }

        //- gamma(d) for d >= 0 (0 beyond the support)
        scalar operator()(const scalar d) const;

        //- The inverse: d with gamma(d) = g, for g in [0, 1/2] (0 for
        //  g >= 1/2, the support for g <= 0)
        scalar distance(const scalar g) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#ifdef NoRepository
    #include "kernelCutFractionTemplates.C"
#endif

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
