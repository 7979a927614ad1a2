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
    Foam::sphPairTerms

Description
    The per-pair terms of the fluid equations (see sphCloud.H), as small
    inline functions used by the pair loops of sphCloud.

    Each returns the part of a pair term that is symmetric in a and b, so
    that a loop evaluating each pair once can update both sides: with
    r_ab = r_a - r_b, u_ab = u_a - u_b and grad_a W_ab = F r_ab,
    \verbatim
        D rho_a/Dt += m_b continuity       D rho_b/Dt += m_a continuity
        xsph_a     -= m_b xsph u_ab        xsph_b     += m_a xsph u_ab
        a_a        += m_b (pressure r_ab + viscous u_ab)
        a_b        -= m_a (pressure r_ab + viscous u_ab)
    \endverbatim
    Keep them branch-free: they are evaluated in OpenMP simd loops, where
    pairs beyond the support (F = W = 0) must give exact zeros.

\*---------------------------------------------------------------------------*/

#ifndef sphPairTerms_H
#define sphPairTerms_H

#include "scalar.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace sphPairTerms
{

//- Continuity: u_ab . grad_a W_ab (times m_b iE_b for a, m_a iE_a for b,
//  iE = 1/eps in the fluidDensity form, else 1)
inline scalar continuity(const scalar F, const scalar uabDotRab)
{
    return F*uabDotRab;
}


//- XSPH: W_ab/rhoHat_ab with rhoHat_ab = (rho_a + rho_b)/2, from
//  invRhoSum = 1/(rho_a + rho_b)
inline scalar xsph(const scalar W, const scalar invRhoSum)
{
    return 2*W*invRhoSum;
}


//- Pressure: -(P_a iE_b + P_b iE_a) F with the per-particle terms of
//  sphCloud::pack: P = p/rhoBar^2, iE = 1 (the paper's superficialDensity
//  form: -(p_a/rhoBar_a^2 + p_b/rhoBar_b^2) F) or P = p eps/rhoBar^2,
//  iE = 1/eps (fluidDensity form: -(p_a/rho_a^2 + p_b/rho_b^2)
//  F/(eps_a eps_b), rho = rhoBar/eps); symmetric in a and b either way
inline scalar pressure
(
    const scalar F,
    const scalar Pa,
    const scalar iEa,
    const scalar Pb,
    const scalar iEb
)
{
    return -(Pa*iEb + Pb*iEa)*F;
}


//- Morris viscosity: nu (1/rho_a + 1/rho_b) (r_ab . grad_a W_ab)
//  /(r_ab^2 + delta^2), from invR2Eta2 = 1/(r_ab^2 + delta^2)
inline scalar viscous
(
    const scalar F,
    const scalar r2,
    const scalar nu,
    const scalar invRhoa,
    const scalar invRhob,
    const scalar invR2Eta2
)
{
    return nu*(invRhoa + invRhob)*F*r2*invR2Eta2;
}


//- Molteni-Colagrossi density diffusion: (r_ab . grad_a W_ab)
//  /(r_ab^2 + delta^2), from invR2Eta2 = 1/(r_ab^2 + delta^2), to be
//  multiplied by 2 V_b (rho_a - rho_b) for a and 2 V_a (rho_b - rho_a)
//  for b
inline scalar diffusion
(
    const scalar F,
    const scalar r2,
    const scalar invR2Eta2
)
{
    return F*r2*invR2Eta2;
}


//- The reciprocals of a and b from one division.  A vector division
//  holds the divider for several cycles, a product takes half a cycle
//  (doc/performance.md, "One division for three reciprocals").  Each
//  reciprocal is within a few ulp of its own division
inline void reciprocals
(
    const scalar a,
    const scalar b,
    scalar& invA,
    scalar& invB
)
{
    const scalar i = 1/(a*b);
    invA = i*b;
    invB = i*a;
}


//- The reciprocals of a, b and c from one division
inline void reciprocals
(
    const scalar a,
    const scalar b,
    const scalar c,
    scalar& invA,
    scalar& invB,
    scalar& invC
)
{
    const scalar bc = b*c;
    const scalar i = 1/(a*bc);
    invA = i*bc;
    invB = i*a*c;
    invC = i*a*b;
}


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace sphPairTerms
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
