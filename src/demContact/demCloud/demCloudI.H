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

inline Foam::label Foam::demCloud::size() const
{
    return x_.size();
}

inline const Foam::labelUList& Foam::demCloud::ids() const
{
    return id_;
}

inline const Foam::pointField& Foam::demCloud::positions() const
{
    return x_;
}

inline const Foam::vectorField& Foam::demCloud::U() const
{
    return U_;
}

inline const Foam::vectorField& Foam::demCloud::omega() const
{
    return omega_;
}

inline const Foam::scalarField& Foam::demCloud::d() const
{
    return d_;
}

inline const Foam::scalarField& Foam::demCloud::rho() const
{
    return rho_;
}

inline const Foam::scalarField& Foam::demCloud::mass() const
{
    return mass_;
}

inline const Foam::labelUList& Foam::demCloud::species() const
{
    return species_;
}

inline const Foam::vectorField& Foam::demCloud::contactForce() const
{
    return F_;
}

inline const Foam::vectorField& Foam::demCloud::contactTorque() const
{
    return T_;
}

inline Foam::vectorField& Foam::demCloud::fExt()
{
    return fExt_;
}

inline const Foam::vectorField& Foam::demCloud::fExt() const
{
    return fExt_;
}

inline const Foam::wordList& Foam::demCloud::speciesNames() const
{
    return speciesNames_;
}

inline const Foam::UList<Foam::demMaterial>&
Foam::demCloud::materials() const
{
    return materials_;
}

inline const Foam::contactPropertyTable&
Foam::demCloud::pairProperties() const
{
    return *pairs_;
}

inline const Foam::normalContactModel&
Foam::demCloud::normalModel() const
{
    return *normal_;
}

inline const Foam::dampingModel& Foam::demCloud::damping() const
{
    return *damping_;
}

inline const Foam::tangentialContactModel&
Foam::demCloud::tangentialModel() const
{
    return *tangential_;
}

inline const Foam::rollingResistanceModel&
Foam::demCloud::rollingModel() const
{
    return *rolling_;
}

inline const Foam::labelList& Foam::demCloud::wallMaterials() const
{
    return wallMaterial_;
}

inline const Foam::vector& Foam::demCloud::g() const
{
    return g_;
}

inline const Foam::wallList& Foam::demCloud::walls() const
{
    return walls_;
}

inline const Foam::particleMassLedger& Foam::demCloud::ledger() const
{
    return *ledger_;
}

inline const Foam::wordList& Foam::demCloud::removalZoneNames() const
{
    return ledger_->slots();
}

inline Foam::label Foam::demCloud::nPairContacts() const
{
    return nPairContacts_;
}

inline Foam::label Foam::demCloud::nWallContacts() const
{
    return nWallContacts_;
}

inline Foam::label Foam::demCloud::nSubCycles() const
{
    return integrator_.nSubCycles();
}

inline Foam::scalar Foam::demCloud::deltaTDem() const
{
    return integrator_.deltaT();
}

inline Foam::label Foam::demCloud::nRebuilds() const
{
    return lists_.nBuilds();
}

inline const Foam::PtrList<Foam::demInjectionModel>&
Foam::demCloud::injectors() const
{
    return injectors_;
}

inline const Foam::boundBox& Foam::demCloud::domain() const
{
    return domain_;
}


// ************************************************************************* //
