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

#include "sphCloud.H"
#include "IOField.H"
#include "OFstream.H"
#include "OSspecific.H"
#include "writeMarker.H"

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

// Read one restart field of the fluid, or return false if absent
template<class Type>
bool readField
(
    const Foam::Time& runTime,
    const Foam::word& cloudName,
    const Foam::word& fieldName,
    Foam::List<Type>& field,
    const bool mandatory
)
{
    using namespace Foam;

    IOobject io
    (
        fieldName,
        runTime.timeName(),
        cloudName,
        runTime,
        IOobject::MUST_READ,
        IOobject::NO_WRITE,
        false
    );

    if (!io.typeHeaderOk<IOField<Type>>(true))
    {
        if (mandatory)
        {
            FatalIOError
            (
                FUNCTION_NAME, __FILE__, __LINE__, io.objectPath()
            )   << "restart field " << io.objectPath() << " is missing or"
                << " unreadable" << exit(FatalIOError);
        }
        return false;
    }

    IOField<Type> fld(io);
    field.transfer(fld);
    return true;
}


// Write one field as an OpenFOAM IOField, at full precision
template<class Type>
void writeField
(
    const Foam::Time& runTime,
    const Foam::word& timeName,
    const Foam::word& cloudName,
    const Foam::word& fieldName,
    const Foam::UList<Type>& field
)
{
    using namespace Foam;

    IOobject io
    (
        fieldName,
        timeName,
        cloudName,
        runTime,
        IOobject::NO_READ,
        IOobject::NO_WRITE,
        false
    );

    OFstream os
    (
        io.objectPath(),
        runTime.writeFormat(),
        IOstream::currentVersion,
        runTime.writeCompression()
    );

    // Restart must continue exactly: 17 digits round-trip a double
    os.precision(17);

    io.writeHeader(os, IOField<Type>::typeName);
    os << field << nl;
    IOobject::writeEndDivider(os);
}

} // End anonymous namespace


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

bool Foam::sphCloud::readRestart()
{
    const fileName dir(time_.timePath()/name());

    // A folder written by a run has every field; a hand-made initial
    // state needs positions, U and rho only
    const bool written = writeMarker::found(time_);

    IOobject posIO
    (
        "positions",
        time_.timeName(),
        name(),
        time_,
        IOobject::MUST_READ,
        IOobject::NO_WRITE,
        false
    );
    if (!posIO.typeHeaderOk<IOField<vector>>(true))
    {
        // A fluid folder without positions (restart fields partly there,
        // or emptied): never build a new fluid in its place
        if (isDir(dir))
        {
            FatalIOError
            (
                FUNCTION_NAME, __FILE__, __LINE__, posIO.objectPath()
            )   << "restart field " << posIO.objectPath() << " is missing"
                << " or unreadable next to the fluid's other fields in "
                << dir << ": the fluid is not built afresh from"
                << " 'initialFluid' at a restart" << exit(FatalIOError);
        }
        return false;
    }

    readField(time_, name(), "positions", positions_, true);
    readField(time_, name(), "U", U_, true);
    readField(time_, name(), "rho", rho_, true);

    const label n = positions_.size();
    if (U_.size() != n || rho_.size() != n)
    {
        FatalErrorInFunction
            << "restart fields of " << time_.timeName()/name()
            << " differ in size: positions " << n << ", U " << U_.size()
            << ", rho " << rho_.size() << exit(FatalError);
    }

    if (!readField(time_, name(), "id", ids_, written))
    {
        Info<< "fluid: no " << time_.timeName()/name()/"id"
            << " in the initial state, particles numbered 0.." << n - 1
            << endl;
        ids_.setSize(n);
        forAll(ids_, i)
        {
            ids_[i] = i;
        }
    }
    if (!readField(time_, name(), "mass", mass_, written))
    {
        mass_.setSize(n, eos_.rho0()*dx_*dx_*dx_);
    }
    if (!readField(time_, name(), "eps", eps_, written))
    {
        eps_.setSize(n, 1);
    }
    fInt_.setSize(n, Zero);
    p_.setSize(n);
    forAll(p_, i)
    {
        p_[i] = eos_.p(rho_[i], eps_[i]);
    }

    // The rates of the last step make the restart exact: a folder written
    // by a run must have them all; a hand-made initial state has none
    // (they are evaluated afresh)
    resizeWork();
    wordList rateNames({"dUdt", "drhodt", "dxsph"});
    if (diffusion_->renormalised())
    {
        rateNames.append("gradRho");
    }
    label nRates = 0;
    for (const word& f : rateNames)
    {
        if (isFile(dir/f))
        {
            ++nRates;
        }
    }
    const bool rates = written || nRates > 0;
    if (rates)
    {
        readField(time_, name(), "dUdt", dUdt_, true);
        readField(time_, name(), "drhodt", drhodt_, true);
        readField(time_, name(), "dxsph", dxsph_, true);
        if (diffusion_->renormalised())
        {
            readField(time_, name(), "gradRho", gradRho_, true);
        }
    }

    if
    (
        ids_.size() != n || mass_.size() != n || eps_.size() != n
     || (rates && (dUdt_.size() != n || drhodt_.size() != n
     || dxsph_.size() != n
     || (diffusion_->renormalised() && gradRho_.size() != n)))
    )
    {
        FatalErrorInFunction
            << "restart fields of " << time_.timeName()/name()
            << " differ in size (" << n << " positions)"
            << exit(FatalError);
    }

    if (!rates)
    {
        Info<< "fluid: initial state " << dir << " without the rates "
            << rateNames << ", evaluated afresh" << endl;
        resizeWork();
        rebuild(false);
        updateRates();
    }

    return true;
}


void Foam::sphCloud::writeFields(const word& timeName) const
{
    mkDir(time_.path()/timeName/name());

    writeField(time_, timeName, name(), "positions", positions_);
    writeField(time_, timeName, name(), "U", U_);
    writeField(time_, timeName, name(), "rho", rho_);
    writeField(time_, timeName, name(), "p", p_);
    writeField(time_, timeName, name(), "mass", mass_);
    writeField(time_, timeName, name(), "eps", eps_);
    writeField(time_, timeName, name(), "id", ids_);
    writeField(time_, timeName, name(), "dUdt", dUdt_);
    writeField(time_, timeName, name(), "drhodt", drhodt_);
    writeField(time_, timeName, name(), "dxsph", dxsph_);
    if (diffusion_->renormalised())
    {
        writeField(time_, timeName, name(), "gradRho", gradRho_);
    }
}


void Foam::sphCloud::writeVTK() const
{
    vtk_.open(positions_);
    vtk_.write("U", U_);
    vtk_.write("rho", rho_);
    vtk_.write("p", p_);
    vtk_.write("eps", eps_);
    vtk_.write("id", ids_);
    vtk_.close();
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::sphCloud::report(Ostream& os) const
{
    const label n = size();
    scalar uMax = 0;
    scalar rMin = GREAT, rMax = -GREAT;
    for (label i = 0; i < n; ++i)
    {
        uMax = max(uMax, magSqr(U_[i]));
        const scalar r = rho_[i]/(eps_[i]*eos_.rho0());
        rMin = min(rMin, r);
        rMax = max(rMax, r);
    }

    os  << "fluid: " << n << " particles, max |U| " << std::sqrt(uMax)
        << ", rho/(eps rho0) " << rMin << " .. " << rMax
        << ", deltaT " << time_.deltaTValue()
        << ", removed " << nRemoved_
        << ", steps set by a wall contact " << wallModel_->nLimited()
        << ", drifts through a wall undone " << wallModel_->nCrossings()
        << endl;
}


void Foam::sphCloud::reportTimings(Ostream& os) const
{
    const timings& t = timings_;
    const scalar total = max(t.total(), SMALL);
    const label hwm = memoryKB("VmHWM");

    os  << "fluid timing: " << t.nSteps << " steps, "
        << t.particleSteps/max(t.total() - t.output, SMALL)
        << " particle-steps/s (evolve), " << t.nRebuilds << " rebuilds ("
        << t.nRegrids << " binned twice after a removal)"
        << nl
        << "    CPU: evolve " << t.cpu << " s, "
        << t.particleSteps/max(t.cpu, SMALL)
        << " particle-steps per CPU-second, pair loops " << t.cpuForces
        << " s (" << 100*t.cpuForces/max(t.cpu, SMALL) << " %)" << nl
        << "    search " << t.search << " s (" << 100*t.search/total
        << " %), forces " << t.forces << " s (" << 100*t.forces/total
        << " %), walls " << t.walls << " s (" << 100*t.walls/total
        << " %), integration " << t.integration << " s ("
        << 100*t.integration/total << " %), output " << t.output << " s ("
        << 100*t.output/total << " %)" << nl
        << "    wall queries " << t.wallQueries << ", of which searched the"
        << " walls' octrees " << t.wallSearches << " ("
        << 100*t.wallSearches/max(t.wallQueries, scalar(1)) << " %)" << nl
        << "    memory: peak " << hwm << " kB, "
        << 1024.0*(hwm - baseMemory_)/max(size(), label(1))
        << " B/particle above the " << baseMemory_
        << " kB before the fluid" << endl;
}


bool Foam::sphCloud::writeObject
(
    IOstream::streamFormat,
    IOstream::versionNumber,
    IOstream::compressionType,
    const bool
) const
{
    const double t0 = now();

    writeFields(time_.timeName());
    writeVTK();

    timings_.output += now() - t0;

    report(Info);
    if (profiling_)
    {
        reportTimings(Info);
    }

    return true;
}


bool Foam::sphCloud::writeData(Ostream&) const
{
    return true;
}


// ************************************************************************* //
