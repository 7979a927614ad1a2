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

Application
    dempsphFoam

Group
    grpLagrangianSolvers

Description
    Transient solver for particle-laden free-surface flow: the fluid as
    weakly compressible SPH particles, the grains as DEM spheres, coupled
    two-way through a local averaging technique (Markauskas,
    Kruggel-Emden & Scherer, "Numerical study of wet plastic particle
    separation using a coupled DEM-SPH method").

    No mesh is needed: the case holds system/controlDict and property
    dictionaries under constant/ (sphProperties, demProperties,
    wallProperties, couplingProperties, g).  Either cloud may be absent
    (pure SPH or pure DEM runs).

    Per time step: the time step is the smallest limit of the clouds
    (acoustic/viscous/force criteria of SPH; DEM sub-cycles inside it),
    walls move to the new time, the coupling exchanges forces, the fluid
    and the grains advance, and results are written at write times
    (restart fields in the time folders, VTK for ParaView in VTK/).  Each
    time folder is completed by a marker, uniform/writeComplete, written
    last: a restart refuses a folder that a killed run left half written.

\*---------------------------------------------------------------------------*/

#include "argList.H"
#include "Time.H"
#include "wallList.H"
#include "sphCloud.H"
#include "demCloud.H"
#include "demSphCoupling.H"
#include "runProgress.H"
#include "writeLastGoodState.H"
#include "writeMarker.H"
#include "IFstream.H"
#include <cfenv>
#include <cmath>

using namespace Foam;

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

int main(int argc, char *argv[])
{
    argList::addNote
    (
        "Transient solver for particle-laden free-surface flow:"
        " weakly compressible SPH fluid coupled two-way with DEM spheres."
    );

    // Domain decomposition over Pstream is designed for (global particle
    // ids, halo-aware neighbour search) but not yet implemented
    argList::noParallel();

    #include "setRootCaseLists.H"
    #include "checkInput.H"
    #include "createTime.H"
    #include "restoreTime.H"
    #include "createFields.H"

    // The walls the run starts from, for ParaView
    walls.writeVTK();

    // Set-up done: overflow traps again (checkInput.H)
    feenableexcept(fpeTraps & FE_OVERFLOW);

    Info<< "\nStarting time loop\n" << endl;

    while (runTime.run())
    {
        #include "setDeltaT.H"

        ++runTime;

        walls.move();

        #include "evolveClouds.H"

        runTime.write();

        progress.step();
        bool briefProgress = false;
        if (runTime.writeTime())
        {
            // Last in the time folder: the marker that it is complete
            marker.write();
            walls.writeVTK();
            #include "reportProgress.H"
        }
        else if (progress.due())
        {
            briefProgress = true;
            #include "reportProgress.H"
        }
    }

    const bool briefProgress = false;
    #include "reportProgress.H"
    runTime.printExecutionTime(Info);

    Info<< "End\n" << endl;

    return 0;
}

// ************************************************************************* //
