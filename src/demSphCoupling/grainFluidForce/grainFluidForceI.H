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

#include "mathematicalConstants.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

inline Foam::grainFluidForce::grainFluidForce
(
    const dragModel& drag,
    const scalar rhoF,
    const scalar nu,
    const vector& g,
    const wetnessModel& wetness
)
:
    drag_(drag),
    rhoF_(rhoF),
    nu_(nu),
    g_(g),
    wetness_(wetness)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

inline const Foam::dragModel& Foam::grainFluidForce::drag() const
{
    return drag_;
}


inline Foam::scalar Foam::grainFluidForce::rhoF() const
{
    return rhoF_;
}


inline Foam::scalar Foam::grainFluidForce::nu() const
{
    return nu_;
}


inline const Foam::vector& Foam::grainFluidForce::g() const
{
    return g_;
}


inline const Foam::wetnessModel& Foam::grainFluidForce::wetnessLaw() const
{
    return wetness_;
}


inline Foam::scalar Foam::grainFluidForce::drySum(const scalar d) const
{
    return wetness_.drySum(d);
}


inline Foam::scalar Foam::grainFluidForce::wetSum(const scalar d) const
{
    return wetness_.wetSum(d);
}


inline Foam::scalar Foam::grainFluidForce::wetness
(
    const scalar S,
    const scalar d
) const
{
    return wetness_.wetness(S, d);
}


inline bool Foam::grainFluidForce::needsOpenFraction
(
    const scalar S,
    const scalar d
) const
{
    return wetness_.needsOpenFraction(S, d);
}


inline Foam::vector Foam::grainFluidForce::F
(
    const scalar d,
    const scalar eps,
    const vector& Ur,
    const scalar w
) const
{
    if (w <= 0)
    {
        return Zero;
    }

    const scalar V = constant::mathematical::pi/6*d*d*d;

    return w*(drag_.F(d, eps, Ur, rhoF_, nu_)/eps - V*rhoF_*g_);
}

// ************************************************************************* //
