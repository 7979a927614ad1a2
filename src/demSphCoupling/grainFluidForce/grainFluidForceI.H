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
#include "error.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

inline Foam::grainFluidForce::grainFluidForce
(
    const dragModel& drag,
    const scalar rhoF,
    const scalar nu,
    const vector& g,
    const scalar shepardDry,
    const scalar shepardWet
)
:
    drag_(drag),
    rhoF_(rhoF),
    nu_(nu),
    g_(g),
    shepardDry_(shepardDry),
    shepardWet_(shepardWet),
    surface_(nullptr)
{
    if (!(shepardDry_ > 0 && shepardWet_ > shepardDry_))
    {
        FatalErrorInFunction
            << "need 0 < shepardDry < shepardWet, got shepardDry "
            << shepardDry_ << ", shepardWet " << shepardWet_
            << exit(FatalError);
    }
}


inline Foam::grainFluidForce::grainFluidForce
(
    const dragModel& drag,
    const scalar rhoF,
    const scalar nu,
    const vector& g,
    const kernelWallShare& surface
)
:
    drag_(drag),
    rhoF_(rhoF),
    nu_(nu),
    g_(g),
    shepardDry_(0),
    shepardWet_(1),
    surface_(&surface)
{
    if (!(surface.support() > 0))
    {
        FatalErrorInFunction
            << "submergedFraction wetness needs a kernel" << exit(FatalError);
    }
}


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


inline Foam::scalar Foam::grainFluidForce::shepardDry() const
{
    return shepardDry_;
}


inline Foam::scalar Foam::grainFluidForce::shepardWet() const
{
    return shepardWet_;
}


inline bool Foam::grainFluidForce::submergedFraction() const
{
    return surface_;
}


inline Foam::scalar Foam::grainFluidForce::drySum(const scalar d) const
{
    return surface_ ? (*surface_)(0.5*d) : shepardDry_;
}


inline Foam::scalar Foam::grainFluidForce::wetSum(const scalar d) const
{
    return surface_ ? 1 - (*surface_)(0.5*d) : shepardWet_;
}


inline Foam::scalar Foam::grainFluidForce::wetness(const scalar S) const
{
    const scalar w = (S - shepardDry_)/(shepardWet_ - shepardDry_);
    return w < 0 ? 0 : (w > 1 ? 1 : w);
}


inline Foam::scalar Foam::grainFluidForce::wetness
(
    const scalar S,
    const scalar d
) const
{
    if (!surface_)
    {
        return wetness(S);
    }

    // Depth of the centre under a plane surface with this Shepard sum
    const scalar r = 0.5*d;
    const kernelWallShare& gamma = *surface_;
    if (S <= gamma(r))
    {
        return 0;
    }
    if (S >= 1 - gamma(r))
    {
        return 1;
    }
    const scalar z = S >= 0.5 ? gamma.distance(1 - S) : -gamma.distance(S);

    // Submerged volume fraction of the sphere (spherical cap)
    const scalar zeta = z < -r ? -1 : (z > r ? 1 : z/r);
    return 0.25*sqr(1 + zeta)*(2 - zeta);
}


inline bool Foam::grainFluidForce::needsOpenFraction
(
    const scalar S,
    const scalar d
) const
{
    return 2*S > drySum(d) && S < wetSum(d);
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
