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

// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

inline Foam::label Foam::sphCloud::size() const
{
    return positions_.size();
}


inline const Foam::labelList& Foam::sphCloud::ids() const
{
    return ids_;
}


inline const Foam::pointField& Foam::sphCloud::positions() const
{
    return positions_;
}


inline const Foam::vectorField& Foam::sphCloud::U() const
{
    return U_;
}


inline Foam::vectorField& Foam::sphCloud::U()
{
    return U_;
}


inline const Foam::scalarField& Foam::sphCloud::rho() const
{
    return rho_;
}


inline Foam::scalarField& Foam::sphCloud::rho()
{
    return rho_;
}


inline const Foam::scalarField& Foam::sphCloud::p() const
{
    return p_;
}


inline const Foam::scalarField& Foam::sphCloud::mass() const
{
    return mass_;
}


inline const Foam::scalarField& Foam::sphCloud::eps() const
{
    return eps_;
}


inline Foam::scalarField& Foam::sphCloud::eps()
{
    return eps_;
}


inline const Foam::vectorField& Foam::sphCloud::fInt() const
{
    return fInt_;
}


inline Foam::vectorField& Foam::sphCloud::fInt()
{
    return fInt_;
}


inline const Foam::vectorField& Foam::sphCloud::dUdt() const
{
    return dUdt_;
}


inline const Foam::scalarField& Foam::sphCloud::drhodt() const
{
    return drhodt_;
}


inline const Foam::vectorField& Foam::sphCloud::xsphCorrection() const
{
    return dxsph_;
}


inline const Foam::vectorField& Foam::sphCloud::densityGradient() const
{
    return gradRho_;
}


inline Foam::scalar Foam::sphCloud::h() const
{
    return h_;
}


inline Foam::scalar Foam::sphCloud::dx() const
{
    return dx_;
}


inline Foam::scalar Foam::sphCloud::rho0() const
{
    return eos_.rho0();
}


inline Foam::scalar Foam::sphCloud::c() const
{
    return eos_.c();
}


inline Foam::scalar Foam::sphCloud::nu() const
{
    return nu_;
}


inline const Foam::vector& Foam::sphCloud::g() const
{
    return g_;
}


inline const Foam::sphKernel& Foam::sphCloud::kernel() const
{
    return *kernel_;
}


inline const Foam::taitEquationOfState& Foam::sphCloud::eos() const
{
    return eos_;
}


inline Foam::label Foam::sphCloud::nRemoved() const
{
    return nRemoved_;
}


inline Foam::label Foam::sphCloud::nWallCrossings() const
{
    return wallModel_->nCrossings();
}


inline const Foam::sphCloud::timings& Foam::sphCloud::timing() const
{
    return timings_;
}


inline Foam::vectorField& Foam::sphCloud::gradEps()
{
    if (gradEps_.size() != size())
    {
        gradEps_.setSize(size(), Zero);
    }
    return gradEps_;
}


inline const Foam::particleMassLedger& Foam::sphCloud::ledger() const
{
    return *ledger_;
}


inline const Foam::particleRemovalZones& Foam::sphCloud::removalZones() const
{
    return zones_;
}


// ************************************************************************* //
