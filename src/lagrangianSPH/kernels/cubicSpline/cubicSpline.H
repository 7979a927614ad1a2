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
    Foam::sphKernels::cubicSpline

Description
    The cubic spline kernel of Monaghan & Lattanzio, 3D, support 2h
    (the paper's Eq. KernelSpline):
    \verbatim
        W(q) = alpha_D (1 - 3/2 q^2 + 3/4 q^3)   0 <= q < 1
               alpha_D 1/4 (2 - q)^3             1 <= q < 2
               0                                 q >= 2
        q = r/h,  alpha_D = 1/(pi h^3)
    \endverbatim
    evaluated branch-free as alpha_D (t^3/4 - s^3) with t = max(2 - q, 0),
    s = max(1 - q, 0).

    Optional pairing correction (Thomas & Couchman 1992): dW/dq is held at
    its extreme value, dW/dq(2/3) = -alpha_D, for q < 2/3.  The spline's
    gradient goes to zero as two particles approach, so with the paper's
    h = 1.3 dx (about 72 neighbours in 3D, above the cubic spline's pairing
    threshold of Dehnen & Aly 2012) neighbours draw together in pairs:
    water at rest in a tank had a tenth of its particles within dx/3 of
    another after 0.5 s, the drum's spray formed clumps that left at
    10 m/s.  The correction keeps the repulsion between close particles;
    W itself (and so the coupling's fluid fraction) is unchanged.  Measured
    on water at rest in a tank (0.2 m, dx = 1 cm, no damping), after 0.5 s:
    131 particles within dx/3 of another instead of 1125 (wendlandC2: 66).
    In the drum's quick mode it did not lower the pairs (900 against 1000
    after 0.6 s, most of them by the walls), so the tutorials keep the
    paper's kernel.

    References:
    \verbatim
        Monaghan, J.J. (2005). Smoothed particle hydrodynamics.
        Rep. Prog. Phys. 68, 1703-1759.

        Thomas, P.A., Couchman, H.M.P. (1992). Simulating the formation of
        a cluster of galaxies. Mon. Not. R. Astron. Soc. 257, 11-31.

        Dehnen, W., Aly, H. (2012). Improving convergence in smoothed
        particle hydrodynamics simulations without pairing instability.
        Mon. Not. R. Astron. Soc. 425, 1068-1082.
    \endverbatim

Usage
    \verbatim
    kernel  cubicSpline;
    pairingCorrection   yes;    // optional (or in cubicSplineCoeffs), default no
    \endverbatim

SourceFiles
    cubicSpline.C

\*---------------------------------------------------------------------------*/

#ifndef sphKernels_cubicSpline_H
#define sphKernels_cubicSpline_H

#include "sphKernel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace sphKernels
{

/*---------------------------------------------------------------------------*\
                         Class cubicSpline Declaration
\*---------------------------------------------------------------------------*/

class cubicSpline final
:
    public sphKernel
{
    // Private Data

        //- alpha_D = 1/(pi h^3)
        const scalar alpha_;

        //- alpha_D/h: F = (dW/dq)/(h r)
        const scalar alphaOverH_;

        //- dW/dq floor below q = 2/3 (Thomas & Couchman): -1 when on,
        //  q below which it applies: 2/3 when on, -1 (never) when off
        const scalar qFloor_;


    // Private Member Functions

        //- (dW/dq)/alpha_D, with the pairing correction when on
        inline scalar dWdq(const scalar q) const
        {
            const scalar t = max(2 - q, scalar(0));
            const scalar s = max(1 - q, scalar(0));
            const scalar d = -0.75*t*t + 3*s*s;
            return q < qFloor_ ? scalar(-1) : d;
        }


public:

    //- Runtime type information
    TypeName("cubicSpline");


    // Constructors

        //- Construct from the fluid dictionary and the smoothing length
        cubicSpline(const dictionary& dict, const scalar h);


    //- Destructor
    virtual ~cubicSpline() = default;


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
            const scalar t = max(2 - q, scalar(0));
            const scalar s = max(1 - q, scalar(0));
            return alpha_*(0.25*t*t*t - s*s*s);
        }

        //- dW/dr
        virtual scalar dWdr(const scalar r) const
        {
            return alphaOverH_*dWdq(r*invH_);
        }

        //- (dW/dr)/r; dW/dq vanishes at q = 0 so the floor on r is exact
        //  (with the pairing correction F r stays finite: -alpha_D/h)
        virtual scalar F(const scalar r) const
        {
            return alphaOverH_*dWdq(r*invH_)/max(r, 1e-12*h_);
        }

        //- Whether the pairing correction is on
        bool pairingCorrection() const
        {
            return qFloor_ > 0;
        }

        //- Branch-free W and F = fNum/fDen from r^2, for the pair loops
        //  that take F's division into one shared with their own terms
        inline void evaluateQuotient
        (
            const scalar r2,
            scalar& w,
            scalar& fNum,
            scalar& fDen
        ) const
        {
            const scalar r = std::sqrt(r2);
            const scalar q = r*invH_;
            const scalar t = max(2 - q, scalar(0));
            const scalar s = max(1 - q, scalar(0));
            const scalar t2 = t*t;
            const scalar s2 = s*s;
            w = alpha_*(0.25*t2*t - s2*s);
            const scalar d = 3*s2 - 0.75*t2;
            fNum = alphaOverH_*(q < qFloor_ ? scalar(-1) : d);
            fDen = max(r, 1e-12*h_);
        }

        //- Branch-free W and F from r^2, for the pair loops
        inline void evaluate(const scalar r2, scalar& w, scalar& f) const
        {
            scalar fNum, fDen;
            evaluateQuotient(r2, w, fNum, fDen);
            f = fNum/fDen;
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace sphKernels
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
