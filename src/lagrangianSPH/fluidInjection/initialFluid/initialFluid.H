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
    Foam::initialFluid

Description
    The fluid a new run starts from: each region of the 'initialFluid'
    dictionary (any particleRegion) filled on a cubic lattice of spacing
    dx, with its velocity and, optionally, the hydrostatic density of the
    column above (from the highest lattice point plus dx/2, the free
    surface):
    \verbatim
        rhoBar = rho(rho0 |g| depth)     (taitEquationOfState)
    \endverbatim
    A lattice point nearer a wall than wallClearance starts inside the
    repulsive force's range and would be launched: it is moved out along
    the wall normals to the clearance (push: no gap, no mass lost) or left
    out (drop).

    Before any lattice is allocated, each region's particles are estimated
    (particleRegion::latticeEstimate: volume/dx^3, at most the cells of its
    bounding box); more than maxParticles (the cloud's entry, default 5e7:
    about 35 GB at 700 B a particle) in all is a FatalIOError naming the
    file, 'dx', the region, the estimate and the limit.

Usage
    In constant/sphProperties:
    \verbatim
    initialFluid
    {
        wallClearance       0.01;   // optional, default dx/2
        wallClearanceAction push;   // optional: push | drop
        fluidFractionFromGrains false;  // optional: mass and density
                                    // times the grains' eps (coupling)
        column
        {
            type        box;        // any particleRegion
            min         (0 0 0);
            max         (0.2 0.3 0.4);
            U           (0 0 0);    // optional
            hydrostatic true;       // optional
        }
    }
    \endverbatim

SourceFiles
    initialFluid.C

\*---------------------------------------------------------------------------*/

#ifndef initialFluid_H
#define initialFluid_H

#include "DynamicField.H"
#include "pointField.H"
#include "vectorField.H"
#include "scalarField.H"
#include "wallList.H"
#include "taitEquationOfState.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                        Class initialFluid Declaration
\*---------------------------------------------------------------------------*/

class initialFluid
{
    // Private Data

        //- Positions, velocities and superficial densities
        DynamicList<point> positions_;
        DynamicList<vector> U_;
        DynamicList<scalar> rho_;

        //- Do mass and density wait for the grains' fluid fraction?
        bool fluidFractionFromGrains_;


public:

    // Constructors

        //- Fill the regions of fluidDict (the 'initialFluid' dictionary)
        initialFluid
        (
            const dictionary& fluidDict,
            const Time& runTime,
            const wallList& walls,
            const taitEquationOfState& eos,
            const scalar dx,
            const vector& g,
            const scalar maxParticles = 5e7
        );


    // Member Functions

        //- Positions (transferable)
        DynamicList<point>& positions()
        {
            return positions_;
        }

        //- Velocities (transferable)
        DynamicList<vector>& U()
        {
            return U_;
        }

        //- Superficial densities (transferable)
        DynamicList<scalar>& rho()
        {
            return rho_;
        }

        //- Do mass and density wait for the grains' fluid fraction?
        bool fluidFractionFromGrains() const
        {
            return fluidFractionFromGrains_;
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
