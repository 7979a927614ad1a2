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
    Foam::sphKernel

Description
    Abstract base of the SPH smoothing kernels W(r, h), selected at run
    time by the 'kernel' keyword of constant/sphProperties; coefficients,
    if a kernel has any, sit inline or in a <kernel>Coeffs sub-dictionary.

    Every kernel provides W(r), dW/dr and F(r) = (dW/dr)/r, so that
    grad_a W_ab = F(|r_ab|) r_ab with r_ab = r_a - r_b.

    Concrete kernels are 'final' and define a non-virtual, branch-free
    inline evaluate(r2, W, F): the fluid's pair loops are templates on the
    kernel type and call it directly, so the inner loop has no virtual
    call and vectorises.  The base-class evaluate() goes through the
    virtual functions: any further kernel works at once (slower) and can
    be given a fast path later.

SourceFiles
    sphKernel.C
    sphKernelNew.C

\*---------------------------------------------------------------------------*/

#ifndef sphKernel_H
#define sphKernel_H

#include "dictionary.H"
#include "vector.H"
#include "autoPtr.H"
#include "runTimeSelectionTables.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                          Class sphKernel Declaration
\*---------------------------------------------------------------------------*/

class sphKernel
{
protected:

    // Protected Data

        //- Coefficients (<kernel>Coeffs or the dictionary itself)
        const dictionary coeffs_;

        //- Smoothing length
        const scalar h_;

        //- 1/h
        const scalar invH_;


public:

    //- Runtime type information
    TypeName("sphKernel");


    // Declare run-time constructor selection table

        declareRunTimeSelectionTable
        (
            autoPtr,
            sphKernel,
            dictionary,
            (const dictionary& dict, const scalar h),
            (dict, h)
        );


    // Constructors

        //- Construct from the fluid dictionary and the smoothing length
        sphKernel(const dictionary& dict, const scalar h);

        //- No copy construct
        sphKernel(const sphKernel&) = delete;

        //- No copy assignment
        void operator=(const sphKernel&) = delete;


    // Selectors

        //- Select from the dictionary's 'kernel' entry
        static autoPtr<sphKernel> New
        (
            const dictionary& dict,
            const scalar h
        );


    //- Destructor
    virtual ~sphKernel() = default;


    // Member Functions

        //- Smoothing length
        scalar h() const
        {
            return h_;
        }

        //- Support radius in units of h (W = 0 for r >= supportFactor h)
        virtual scalar supportFactor() const = 0;

        //- Support radius
        scalar support() const
        {
            return supportFactor()*h_;
        }

        //- Kernel value
        virtual scalar W(const scalar r) const = 0;

        //- Radial derivative dW/dr (<= 0)
        virtual scalar dWdr(const scalar r) const = 0;

        //- (dW/dr)/r, finite at r = 0
        virtual scalar F(const scalar r) const = 0;

        //- Gradient with respect to r_a of W(|r_ab|), r_ab = r_a - r_b
        vector gradW(const vector& rab) const
        {
            return F(mag(rab))*rab;
        }

        //- W and F from r^2 (the pair-loop interface; concrete kernels
        //  hide this with a branch-free inline version)
        void evaluate(const scalar r2, scalar& w, scalar& f) const
        {
            const scalar r = std::sqrt(r2);
            w = W(r);
            f = F(r);
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
