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

#include "demIntegrator.H"
#include "demCloud.H"
#include "mathematicalConstants.H"
#include <cmath>

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::demIntegrator::demIntegrator(const dictionary& dict)
:
    subCycle_(dict.lookupOrDefault<Switch>("subCycle", true)),
    rayleighFraction_(dict.lookupOrDefault<scalar>("rayleighFraction", 0.2)),
    nStepsPerContact_(dict.lookupOrDefault<scalar>("nStepsPerContact", 25)),
    maxOuterDeltaT_(dict.lookupOrDefault<scalar>("maxDeltaT", VGREAT)),
    nSubCycles_(0),
    deltaT_(0)
{
    if (!(rayleighFraction_ > 0) || !(nStepsPerContact_ > 0))
    {
        FatalIOErrorInFunction(dict)
            << "entries 'rayleighFraction' and 'nStepsPerContact' must be"
            << " > 0, got " << rayleighFraction_ << ", "
            << nStepsPerContact_ << nl << exit(FatalIOError);
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::demIntegrator::stableDeltaT(const demCloud& cloud) const
{
    const UList<demMaterial>& materials = cloud.materials();
    const labelUList& species = cloud.species();
    const scalarField& d = cloud.d();
    const vectorField& U = cloud.U();
    const label nSp = materials.size();

    // Smallest diameter of each species, present or to be injected
    scalarList dMin(nSp, VGREAT);
    scalar vMax = 0;
    forAll(d, i)
    {
        dMin[species[i]] = min(dMin[species[i]], d[i]);
        vMax = max(vMax, mag(U[i]));
    }
    for (const demInjectionModel& inj : cloud.injectors())
    {
        for (const label s : inj.species())
        {
            dMin[s] = min(dMin[s], inj.dMin());
        }
        vMax = max(vMax, mag(inj.U0()));
    }

    // Fastest wall point
    scalar vWall = 0;
    for (const triSurfaceWall& w : cloud.walls())
    {
        if (w.moving() && w.active())
        {
            const pointField corners(w.bounds().points());
            for (const point& p : corners)
            {
                vWall = max(vWall, mag(w.velocity(p)));
            }
        }
    }

    // Largest relative impact speed (and a floor against zero)
    const scalar vRef = max(2*vMax + vWall, 1e-3);

    scalar dt = VGREAT;
    const contactPropertyTable& pairs = cloud.pairProperties();
    const normalContactModel& normal = cloud.normalModel();
    for (label s = 0; s < nSp; ++s)
    {
        if (dMin[s] >= VGREAT)
        {
            continue;
        }
        const demMaterial& ms = materials[s];
        const scalar Rs = 0.5*dMin[s];
        const scalar mS = ms.rho()*constant::mathematical::pi/6*pow3(dMin[s]);

        dt = min(dt, rayleighFraction_*ms.rayleighTime(Rs));

        for (label t = 0; t < nSp; ++t)
        {
            if (dMin[t] >= VGREAT)
            {
                continue;
            }
            const scalar Rt = 0.5*dMin[t];
            const scalar mT =
                materials[t].rho()*constant::mathematical::pi/6*pow3(dMin[t]);
            const scalar tc = normal.contactTime
            (
                Rs*Rt/(Rs + Rt), mS*mT/(mS + mT), pairs(s, t).Estar, vRef
            );
            dt = min(dt, tc/nStepsPerContact_);
        }
        for (const label wm : cloud.wallMaterials())
        {
            const scalar tc =
                normal.contactTime(Rs, mS, pairs(s, wm).Estar, vRef);
            dt = min(dt, tc/nStepsPerContact_);
        }
    }

    return dt;
}


Foam::scalar Foam::demIntegrator::maxDeltaT(const demCloud& cloud) const
{
    if (subCycle_)
    {
        return maxOuterDeltaT_;
    }
    return min(stableDeltaT(cloud), maxOuterDeltaT_);
}


void Foam::demIntegrator::setSteps(const scalar Dt, const scalar dtStable)
{
    nSubCycles_ = max(label(1), label(std::ceil(Dt/dtStable - 1e-9)));
    deltaT_ = Dt/nSubCycles_;
}


// ************************************************************************* //
