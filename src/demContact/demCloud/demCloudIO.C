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

Description
    Restart state of the grains in <time>/grains/ (IOFields written at full
    precision so that a restart continues exactly) and the VTK output.

\*---------------------------------------------------------------------------*/

#include "demCloud.H"
#include "vectorIOField.H"
#include "scalarIOField.H"
#include "labelIOList.H"
#include "grainsIO.H"
#include "writeMarker.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::demCloud::readState()
{
    IOobject posIO(grainsFile(time_, "positions"));

    // A folder written by a run has every file: none is defaulted; a
    // hand-made initial state needs positions and d only
    const bool written = writeMarker::found(time_);
    const fileName dir(time_.timePath()/"grains");

    if (!posIO.typeHeaderOk<vectorIOField>(true) && isDir(dir))
    {
        FatalIOError
        (
            FUNCTION_NAME, __FILE__, __LINE__, posIO.objectPath()
        )   << "restart field " << posIO.objectPath() << " of the grains is"
            << " missing or unreadable next to the other files of " << dir
            << exit(FatalIOError);
    }

    if (posIO.typeHeaderOk<vectorIOField>(true))
    {
        const vectorIOField pos(posIO);
        const label n = pos.size();

        scalarField d(n, 0);
        readGrainsField<scalarIOField>(time_, "d", n, d, true);
        vectorField U(n, Zero);
        vectorField omega(n, Zero);
        labelList species(n, Zero);
        labelList id(identity(n));
        readGrainsField<vectorIOField>(time_, "U", n, U, written);
        readGrainsField<vectorIOField>(time_, "omega", n, omega, written);
        readGrainsField<labelIOList>(time_, "species", n, species, written);
        readGrainsField<labelIOList>(time_, "id", n, id, written);

        scalarField rho(n, 0);
        forAll(species, i)
        {
            if (species[i] < 0 || species[i] >= materials_.size())
            {
                FatalErrorInFunction
                    << "species " << species[i] << " of grain " << i
                    << " out of range 0.." << materials_.size() - 1 << nl
                    << exit(FatalError);
            }
            rho[i] = materials_[species[i]].rho();
        }
        readGrainsField<scalarIOField>(time_, "rho", n, rho, written);

        forAll(pos, i)
        {
            append(id[i], pos[i], U[i], omega[i], d[i], rho[i], species[i]);
        }

        readGrainsField<vectorIOField>(time_, "F", n, F_, written);
        readGrainsField<vectorIOField>(time_, "torque", n, T_, written);

        // Tangential springs
        history_.read(time_, written);

        Info<< "Read " << n << " grains from "
            << time_.timeName()/"grains" << endl;
    }

    // Cloud state: ids, injectors (the mass books are the ledger's)
    IOobject stateIO(grainsFile(time_, "cloudProperties"));
    if (written && isDir(dir) && !stateIO.typeHeaderOk<IOdictionary>(true))
    {
        FatalIOError
        (
            FUNCTION_NAME, __FILE__, __LINE__, stateIO.objectPath()
        )   << "cloud state " << stateIO.objectPath() << " (next id, the"
            << " injectors' state) is missing or unreadable"
            << exit(FatalIOError);
    }
    if (stateIO.typeHeaderOk<IOdictionary>(true))
    {
        const IOdictionary state(stateIO);
        nextId_ = max(nextId_, state.lookupOrDefault<label>("nextId", 0));

        const dictionary* injPtr = state.findDict("injectors");
        if (injPtr)
        {
            for (demInjectionModel& inj : injectors_)
            {
                const dictionary* iPtr = injPtr->findDict(inj.name());
                if (iPtr)
                {
                    inj.readState(*iPtr);
                }
            }
        }
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::demCloud::writeVTK() const
{
    vtk_.open(x_);
    vtk_.write("U", U_);
    vtk_.write("omega", omega_);
    vtk_.write("d", d_);
    vtk_.write("rho", rho_);
    vtk_.write("species", species_);
    vtk_.write("id", id_);
    vtk_.close();
}


bool Foam::demCloud::writeObject
(
    IOstream::streamFormat fmt,
    IOstream::versionNumber ver,
    IOstream::compressionType cmp,
    const bool valid
) const
{
    const word inst(time_.timeName());
    auto io = [&](const word& name)
    {
        return IOobject
        (
            name, inst, "grains", time_,
            IOobject::NO_READ, IOobject::NO_WRITE, false
        );
    };

    // Full precision: a restart must continue exactly
    const unsigned int oldPrecision = IOstream::defaultPrecision(17);

    bool ok = true;
    ok = vectorIOField(io("positions"), x_).writeObject(fmt, ver, cmp, valid)
      && ok;
    ok = vectorIOField(io("U"), U_).writeObject(fmt, ver, cmp, valid) && ok;
    ok = vectorIOField(io("omega"), omega_).writeObject(fmt, ver, cmp, valid)
      && ok;
    ok = scalarIOField(io("d"), d_).writeObject(fmt, ver, cmp, valid) && ok;
    ok = scalarIOField(io("rho"), rho_).writeObject(fmt, ver, cmp, valid)
      && ok;
    ok = labelIOList(io("species"), species_).writeObject(fmt, ver, cmp, valid)
      && ok;
    ok = labelIOList(io("id"), id_).writeObject(fmt, ver, cmp, valid) && ok;
    ok = vectorIOField(io("F"), F_).writeObject(fmt, ver, cmp, valid) && ok;
    ok = vectorIOField(io("torque"), T_).writeObject(fmt, ver, cmp, valid)
      && ok;

    ok = history_.write(time_, fmt, ver, cmp, valid) && ok;

    // Cloud state
    {
        IOdictionary state(io("cloudProperties"));
        state.add("nextId", nextId_);

        dictionary inj;
        for (const demInjectionModel& i : injectors_)
        {
            dictionary s;
            i.writeState(s);
            inj.add(i.name(), s);
        }
        state.add("injectors", inj);

        // ASCII whatever the case format: its scalarList entries are read
        // back through a dictionary, which cannot read binary lists
        ok = state.regIOobject::writeObject(IOstream::ASCII, ver, cmp, valid)
          && ok;
    }

    IOstream::defaultPrecision(oldPrecision);

    if (writeVTK_)
    {
        writeVTK();
    }

    Info<< "Grains: " << size() << " particles, "
        << contactsPerParticle() << " contacts per particle, "
        << nSubCycles() << " sub-cycles of " << deltaTDem() << " s, kinetic"
        << " energy " << kineticEnergy() << " J" << nl
        << "    DEM: " << particleStepsPerSecond() << " particle-steps/s ("
        << evolveTime_ << " s in evolve), " << particleStepsPerCpuSecond()
        << " per CPU second (" << evolveCpuTime_ << " s), " << nRebuilds()
        << " neighbour-list rebuilds (" << rebuildTime_ << " s)" << endl;

    return ok;
}


// ************************************************************************* //
