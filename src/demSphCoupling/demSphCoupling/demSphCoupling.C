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

#include "demSphCoupling.H"
#include "checkKeywords.H"
#include "readBounded.H"
#include "sphCloud.H"
#include "demCloud.H"
#include "cubicSpline.H"
#include "wendlandC2.H"
#include "labelIOField.H"
#include "scalarIOField.H"
#include "vectorIOField.H"
#include <algorithm>

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(demSphCoupling, 0);
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::demSphCoupling::write() const
{
    const fileName local("coupling");

    auto io = [&](const word& name)
    {
        return
            IOobject
            (
                name,
                time_.timeName(),
                local,
                time_,
                IOobject::NO_READ,
                IOobject::NO_WRITE,
                false
            );
    };

    labelIOField(io("id"), idsAtUpdate_).write();
    scalarIOField(io("eps"), exchange_.grainEps()).write();
    vectorIOField(io("Uf"), exchange_.grainFluidVelocity()).write();
    vectorIOField(io("Fint"), exchange_.grainForce()).write();
    scalarIOField(io("wetness"), exchange_.wetness()).write();
}


template<class Kernel>
void Foam::demSphCoupling::exchange(const Kernel& kernel)
{
    // Open fraction of the kernel at p: the nearest wall within the
    // support cuts it (a corner's second wall is not counted)
    const wallList& walls = grains_.walls();
    const bool cut = openFractionAtWalls_ && walls.size();
    const kernelCutFraction& share = kernelCut_;
    const scalar R = share.support();
    auto openFraction = [cut, &walls, &share, R](const point& p)
    {
        return cut ? 1 - share(walls.nearestDistance(p, R)) : scalar(1);
    };

    exchange_.compute
    (
        kernel, epsMin_, force_,
        fluid_.positions(), Vf_, fluid_.U(),
        grains_.positions(), grains_.d(), grains_.U(),
        fluid_.eps(), fluid_.fInt(), grains_.fExt(),
        openFraction
    );
    exchange_.fluidFractionGradient
    (
        kernel, epsMin_, fluid_.positions(), grains_.positions(),
        fluid_.eps(), fluid_.gradEps()
    );
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::demSphCoupling::demSphCoupling
(
    const Time& runTime,
    sphCloud& fluid,
    demCloud& grains
)
:
    time_(runTime),
    fluid_(fluid),
    grains_(grains),
    dict_
    (
        IOobject
        (
            "couplingProperties",
            runTime.constant(),
            runTime,
            IOobject::MUST_READ_IF_MODIFIED,
            IOobject::NO_WRITE
        )
    ),
    drag_(dragModel::New(dict_)),
    epsMin_(readBounded(dict_, "epsMin", 0.3, 0, 1)),
    kernelCut_(fluid.kernel()),
    wetness_(wetnessModel::New(dict_, kernelCut_)),
    force_(drag_(), fluid.rho0(), fluid.nu(), fluid.g(), wetness_()),
    writeFields_(dict_.getOrDefault<bool>("writeFields", true)),
    openFractionAtWalls_
    (
        dict_.getOrDefault<bool>("openFractionAtWalls", true)
    ),
    exchange_(),
    Vf_(),
    holdFluidDensity_(dict_.getOrDefault<bool>("holdFluidDensity", true)),
    epsOld_(),
    updateInterval_(dict_.getOrDefault<label>("updateInterval", 1)),
    stepsSinceUpdate_(-1),
    afterWrite_(false),
    idsAtUpdate_(),
    elapsed_(0),
    nUpdates_(0),
    wallClock_()
{
    // Every setting here is optional but the drag model: a misspelt one
    // would be ignored.  Coefficients of any drag model may stay.
    {
        DynamicList<word> valid
        ({
            "dragModel", "epsMin", "wetness", "shepardDry", "shepardWet",
            "writeFields", "holdFluidDensity", "openFractionAtWalls",
            "updateInterval"
        });
        for
        (
            const word& model
          : dragModel::dictionaryConstructorTablePtr_->sortedToc()
        )
        {
            valid.append(model + "Coeffs");
        }
        for
        (
            const word& model
          : wetnessModel::dictionaryConstructorTablePtr_->sortedToc()
        )
        {
            valid.append(model + "Coeffs");
        }
        checkKeywords(dict_, "couplingProperties", valid);
    }
    if (updateInterval_ < 1)
    {
        FatalIOErrorInFunction(dict_)
            << "entry 'updateInterval' must be at least 1 (fluid steps),"
            << " got " << updateInterval_ << " in " << dict_.name()
            << exit(FatalIOError);
    }

    Info<< "DEM-SPH coupling: drag " << drag_->type()
        << ", epsMin " << epsMin_
        << ", wetness ";
    wetness_->writeInfo(Info);
    Info<< ", kernel support " << fluid.kernel().support()
        << ", holdFluidDensity " << Switch(holdFluidDensity_)
        << ", openFractionAtWalls " << Switch(openFractionAtWalls_)
        << ", updateInterval " << updateInterval_
        << nl << endl;

    // A new fluid lattice through the grains (initialFluid
    // fluidFractionFromGrains): mass and density times eps_a, so that the
    // mixture starts at the fluid's own density (V = m/rhoBar unchanged,
    // hence the same eps_a and fInt)
    if (fluid_.initialFluidFractionPending())
    {
        compute();
        const scalarField eps(fluid_.eps());
        fluid_.setInitialFluidFraction(eps);
        Info<< "DEM-SPH coupling: initial fluid scaled by the fluid fraction"
            << " of the grains, eps " << gMin(eps) << " .. " << gMax(eps)
            << nl << endl;
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::demSphCoupling::compute()
{
    const labelUList& ids = grains_.ids();
    idsAtUpdate_.setSize(ids.size());
    std::copy(ids.begin(), ids.end(), idsAtUpdate_.begin());

    const label nf = fluid_.size();
    const scalarField& mf = fluid_.mass();
    const scalarField& rhof = fluid_.rho();

    Vf_.setSize(nf);
    #pragma omp parallel for schedule(static)
    for (label a = 0; a < nf; ++a)
    {
        Vf_[a] = mf[a]/rhof[a];
    }

    // Concrete (final) kernels: W inlined in the pair loops
    const sphKernel& kernel = fluid_.kernel();

    if (isA<sphKernels::cubicSpline>(kernel))
    {
        exchange(refCast<const sphKernels::cubicSpline>(kernel));
    }
    else if (isA<sphKernels::wendlandC2>(kernel))
    {
        exchange(refCast<const sphKernels::wendlandC2>(kernel));
    }
    else
    {
        exchange(kernel);
    }
}


void Foam::demSphCoupling::update()
{
    // Due every updateInterval steps, counted from the first step of the
    // run and from the first step after each write time
    const bool due =
        stepsSinceUpdate_ < 0 || afterWrite_
     || stepsSinceUpdate_ + 1 >= updateInterval_;
    afterWrite_ = time_.writeTime();

    if (!due)
    {
        ++stepsSinceUpdate_;
        if (time_.writeTime())
        {
            if (writeFields_)
            {
                write();
            }
            report(Info);
        }
        return;
    }
    stepsSinceUpdate_ = 0;

    const scalar start = wallClock_.elapsedTime();

    if (holdFluidDensity_)
    {
        const scalarField& eps = fluid_.eps();
        epsOld_.setSize(eps.size());
        std::copy(eps.begin(), eps.end(), epsOld_.begin());
        compute();
        fluid_.holdFluidDensity(epsOld_);
    }
    else
    {
        compute();
    }

    elapsed_ += wallClock_.elapsedTime() - start;
    ++nUpdates_;

    if (time_.writeTime())
    {
        if (writeFields_)
        {
            write();
        }
        report(Info);
    }
}


void Foam::demSphCoupling::report(Ostream& os) const
{
    const scalar run = wallClock_.elapsedTime();

    os  << "Coupling: " << exchange_.nPairs() << " fluid-grain pairs, "
        << elapsed_ << " s in " << nUpdates_ << " updates";
    if (run > 0)
    {
        os  << " (" << 100*elapsed_/run << " % of the run)";
    }
    os  << endl;
}

// ************************************************************************* //
