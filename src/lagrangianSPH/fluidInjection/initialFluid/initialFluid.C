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

#include "initialFluid.H"
#include "particleRegion.H"
#include "Switch.H"
#include "PtrList.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::initialFluid::initialFluid
(
    const dictionary& fluidDict,
    const Time& runTime,
    const wallList& walls,
    const taitEquationOfState& eos,
    const scalar dx,
    const vector& g,
    const scalar maxParticles
)
:
    positions_(),
    U_(),
    rho_(),
    fluidFractionFromGrains_
    (
        fluidDict.lookupOrDefault<Switch>("fluidFractionFromGrains", false)
    )
{
    const scalar magG = mag(g);
    const vector gHat(magG > 0 ? g/magG : vector::zero);

    // A lattice point nearer a wall than the lattice's own wall distance
    // dx/2 starts inside the repulsive force's range and is launched (from
    // 0.8 r0 with about sqrt(1.5 D), metres per second).  Lattices cut by
    // curved or oblique walls leave such points: they are moved out along
    // the wall normal to the clearance (push, the default: no gap, no mass
    // lost) or left out (drop)
    const scalar clearance =
        (1 - 1e-6)*fluidDict.lookupOrDefault<scalar>("wallClearance", 0.5*dx);
    const word action
    (
        fluidDict.lookupOrDefault<word>("wallClearanceAction", "push")
    );
    if (action != "push" && action != "drop")
    {
        FatalIOErrorInFunction(fluidDict)
            << "entry 'wallClearanceAction' must be push or drop, got "
            << action << exit(FatalIOError);
    }
    const bool push = (action == "push");
    DynamicList<wallContact> contacts;

    // The regions first, each with the particles it would hold: a
    // resolution that needs too many is refused before any lattice is
    // allocated (about 700 B a particle in the cloud)
    PtrList<particleRegion> regions;
    scalar nEstimate = 0;
    for (const entry& e : fluidDict)
    {
        if (!e.isDict())
        {
            continue;
        }
        regions.append(particleRegion::New(e.dict(), runTime));
        const scalar n = regions.last().latticeEstimate(dx);
        nEstimate += n;
        if (nEstimate > maxParticles)
        {
            const dictionary& cloudDict = fluidDict.parent();
            FatalIOErrorInFunction(cloudDict)
                << "entry 'dx' " << dx << ": region '" << e.keyword()
                << "' (" << regions.last().type() << ") of 'initialFluid'"
                << " would hold about " << n << " particles, "
                << nEstimate << " with the regions before it: more than"
                << " the limit maxParticles " << maxParticles
                << " (about " << 700e-9*nEstimate << " GB at 700 B a"
                << " particle)" << nl
                << "    Coarsen 'dx' or, on a machine with the memory,"
                << " raise 'maxParticles' in " << cloudDict.name()
                << exit(FatalIOError);
        }
    }

    label regioni = 0;
    for (const entry& e : fluidDict)
    {
        if (!e.isDict())
        {
            continue;
        }
        const particleRegion* region = &regions[regioni++];
        const dictionary& rDict = e.dict();

        const pointField lattice(region->lattice(dx));
        const vector U0(rDict.lookupOrDefault<vector>("U", Zero));
        const bool hydrostatic =
            rDict.lookupOrDefault<Switch>("hydrostatic", false);

        // Hydrostatic start: the pressure of the column above, from the
        // highest lattice point plus half a spacing (the free surface)
        scalar top = -GREAT;
        for (const point& p : lattice)
        {
            top = max(top, -(p & gHat));
        }
        top += 0.5*dx;

        label nClose = 0;
        const label nBefore = positions_.size();
        for (point p : lattice)
        {
            if (clearance > 0 && !walls.empty())
            {
                contacts.clear();
                walls.findContacts(p, clearance, contacts);
                if (contacts.size())
                {
                    ++nClose;
                    if (!push)
                    {
                        continue;
                    }
                    // Out of each wall in turn (corners: both), checked
                    // once more; a point that cannot be cleared is dropped
                    for (label iter = 0; iter < 3 && contacts.size(); ++iter)
                    {
                        for (const wallContact& c : contacts)
                        {
                            p += (clearance*(1 + 1e-6) - c.distance)*c.normal;
                        }
                        contacts.clear();
                        walls.findContacts(p, clearance, contacts);
                    }
                    if (contacts.size())
                    {
                        continue;
                    }
                }
            }
            positions_.append(p);
            U_.append(U0);
            if (hydrostatic && magG > 0)
            {
                const scalar depth = top + (p & gHat);
                rho_.append(eos.rho(eos.rho0()*magG*depth, 1));
            }
            else
            {
                rho_.append(eos.rho0());
            }
        }

        if (positions_.size() == nBefore)
        {
            FatalIOErrorInFunction(rDict)
                << "region '" << e.keyword() << "' (" << region->type()
                << ") of 'initialFluid' holds no particle at spacing dx "
                << dx << " (" << lattice.size() << " lattice points in it, "
                << nClose << " nearer a wall than " << clearance << "):"
                << " enlarge it or refine dx" << exit(FatalIOError);
        }

        Info<< "fluid: region " << region->name() << " (" << region->type()
            << "): " << positions_.size() - nBefore << " particles";
        if (nClose)
        {
            Info<< " (" << nClose << " lattice points nearer a wall than "
                << clearance << (push ? " moved out)" : " left out)");
        }
        Info<< endl;
    }

}


// ************************************************************************* //
