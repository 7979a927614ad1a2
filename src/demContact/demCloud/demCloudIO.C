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
#include "SortableList.H"

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

// Read an optional field of the grains folder, or leave 'f' as it is
template<class IOType, class ListType>
bool readOptional
(
    const Foam::Time& runTime,
    const Foam::word& name,
    const Foam::label n,
    ListType& f
)
{
    Foam::IOobject io
    (
        name,
        runTime.timeName(),
        "grains",
        runTime,
        Foam::IOobject::MUST_READ,
        Foam::IOobject::NO_WRITE,
        false
    );
    if (!io.template typeHeaderOk<IOType>(true))
    {
        return false;
    }
    IOType field(io);
    if (field.size() != n)
    {
        FatalErrorInFunction
            << "size " << field.size() << " of " << io.objectPath()
            << " does not match the " << n << " entries expected" << Foam::nl
            << Foam::exit(Foam::FatalError);
    }
    f = field;
    return true;
}

} // End anonymous namespace


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::demCloud::readState()
{
    IOobject posIO
    (
        "positions",
        time_.timeName(),
        "grains",
        time_,
        IOobject::MUST_READ,
        IOobject::NO_WRITE,
        false
    );

    if (posIO.typeHeaderOk<vectorIOField>(true))
    {
        const vectorIOField pos(posIO);
        const label n = pos.size();

        scalarField d(n, 0);
        if (!readOptional<scalarIOField>(time_, "d", n, d))
        {
            FatalErrorInFunction
                << "grain diameters " << time_.timeName()/"grains"/"d"
                << " missing next to " << posIO.objectPath() << nl
                << exit(FatalError);
        }
        vectorField U(n, Zero);
        vectorField omega(n, Zero);
        labelList species(n, Zero);
        labelList id(identity(n));
        readOptional<vectorIOField>(time_, "U", n, U);
        readOptional<vectorIOField>(time_, "omega", n, omega);
        readOptional<labelIOList>(time_, "species", n, species);
        readOptional<labelIOList>(time_, "id", n, id);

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
        readOptional<scalarIOField>(time_, "rho", n, rho);

        forAll(pos, i)
        {
            append(id[i], pos[i], U[i], omega[i], d[i], rho[i], species[i]);
        }

        readOptional<vectorIOField>(time_, "F", n, F_);
        readOptional<vectorIOField>(time_, "torque", n, T_);

        // Wall-contact history
        labelList ww(wallSlotWall_);
        vectorField wn(wallSlotNormal_);
        vectorField wx(wallSlotXi_);
        if
        (
            readOptional<labelIOList>(time_, "wallContactWall", ww.size(), ww)
         && readOptional<vectorIOField>
            (time_, "wallContactNormal", wn.size(), wn)
         && readOptional<vectorIOField>(time_, "wallContactXi", wx.size(), wx)
        )
        {
            wallSlotWall_ = ww;
            wallSlotNormal_ = wn;
            wallSlotXi_ = wx;
        }

        // Pair-contact history: (owner id, partner id, spring), sorted
        // into the owner-keyed CSR that rebuildNeighbours() remaps
        labelList owner, partner;
        vectorField xi;
        IOobject ownIO(posIO);
        ownIO.rename("contactOwner");
        if (ownIO.typeHeaderOk<labelIOList>(true))
        {
            owner = labelIOList(ownIO);
            partner.setSize(owner.size());
            xi.setSize(owner.size());
            readOptional<labelIOList>(time_, "contactPartner", owner.size(),
                partner);
            readOptional<vectorIOField>(time_, "contactXi", owner.size(), xi);

            // Order by (owner, partner)
            labelList order(identity(owner.size()));
            std::sort
            (
                order.begin(), order.end(),
                [&](const label a, const label b)
                {
                    return
                        owner[a] < owner[b]
                     || (owner[a] == owner[b] && partner[a] < partner[b]);
                }
            );

            DynamicList<label> owners;
            DynamicList<label> start;
            nbrPartnerId_.setSize(order.size());
            pairXi_.setSize(order.size());
            forAll(order, k)
            {
                const label o = owner[order[k]];
                if (owners.empty() || owners.last() != o)
                {
                    owners.append(o);
                    start.append(k);
                }
                nbrPartnerId_[k] = partner[order[k]];
                pairXi_[k] = xi[order[k]];
            }
            start.append(order.size());
            nbrOwnerId_.transfer(owners);
            nbrStart_.transfer(start);
        }

        Info<< "Read " << n << " grains from "
            << time_.timeName()/"grains" << endl;
    }

    // Cloud state: ids, injectors (the mass books are the ledger's)
    IOobject stateIO
    (
        "cloudProperties",
        time_.timeName(),
        "grains",
        time_,
        IOobject::MUST_READ,
        IOobject::NO_WRITE,
        false
    );
    if (stateIO.typeHeaderOk<IOdictionary>(true))
    {
        const IOdictionary state(stateIO);
        nextId_ = max(nextId_, state.lookupOrDefault<label>("nextId", 0));

        const dictionary* injPtr = state.findDict("injectors");
        if (injPtr)
        {
            for (demInjector& inj : injectors_)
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

    ok = labelIOList(io("wallContactWall"), wallSlotWall_)
        .writeObject(fmt, ver, cmp, valid) && ok;
    ok = vectorIOField(io("wallContactNormal"), wallSlotNormal_)
        .writeObject(fmt, ver, cmp, valid) && ok;
    ok = vectorIOField(io("wallContactXi"), wallSlotXi_)
        .writeObject(fmt, ver, cmp, valid) && ok;

    // Pair springs that are loaded
    {
        DynamicList<label> owner, partner;
        DynamicField<vector> xi;
        forAll(nbrOwnerId_, o)
        {
            for (label k = nbrStart_[o]; k < nbrStart_[o + 1]; ++k)
            {
                if (magSqr(pairXi_[k]) > 0)
                {
                    owner.append(nbrOwnerId_[o]);
                    partner.append(nbrPartnerId_[k]);
                    xi.append(pairXi_[k]);
                }
            }
        }
        ok = labelIOList(io("contactOwner"), owner)
            .writeObject(fmt, ver, cmp, valid) && ok;
        ok = labelIOList(io("contactPartner"), partner)
            .writeObject(fmt, ver, cmp, valid) && ok;
        ok = vectorIOField(io("contactXi"), xi)
            .writeObject(fmt, ver, cmp, valid) && ok;
    }

    // Cloud state
    {
        IOdictionary state(io("cloudProperties"));
        state.add("nextId", nextId_);

        dictionary inj;
        for (const demInjector& i : injectors_)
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
        << nSubCycles_ << " sub-cycles of " << deltaTDem_ << " s, kinetic"
        << " energy " << kineticEnergy() << " J" << nl
        << "    DEM: " << particleStepsPerSecond() << " particle-steps/s ("
        << evolveTime_ << " s in evolve), " << particleStepsPerCpuSecond()
        << " per CPU second (" << evolveCpuTime_ << " s), " << nRebuilds_
        << " neighbour-list rebuilds (" << rebuildTime_ << " s)" << endl;

    return ok;
}


// ************************************************************************* //
