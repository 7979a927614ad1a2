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
    The table of the pair sweeps compiled for each kernel and density
    diffusion, and of the density rates from the sweep's sums for each
    transport velocity and pressure form.  The sweeps (sphCloudTemplates.C) are templates over the
    kernel's type and the diffusion's pairTerm, so that the compiler fuses
    and vectorises exactly the terms a run uses; a run selects its entry
    by the names of its kernel and diffusion.  A kernel or a diffusion
    without an entry runs through the kernel's virtual functions
    (sphKernel), correct but slower.

    To compile the sweeps for a new kernel or diffusion, add one line
    makeSphSweeps(kernel, diffusion) per combination; for a new transport
    velocity or pressure form, makeSphDensityRates(transport, form).

\*---------------------------------------------------------------------------*/

#include "sphCloud.H"
#include "sphCloudTemplates.C"
#include "HashTable.H"
#include "cubicSpline.H"
#include "wendlandC2.H"
#include "noDensityDiffusion.H"
#include "molteniColagrossi.H"
#include "deltaSPH.H"
#include "noTransportVelocity.H"
#include "xsph.H"
#include "boundedXsph.H"
#include "fluidDensity.H"
#include "superficialDensity.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#define makeSphSweeps(Kernel, Diffusion)                                      \
    table.insert                                                              \
    (                                                                         \
        word(Kernel::typeName) + ':' + Diffusion::typeName,                   \
        sweepFunctions                                                        \
        {                                                                     \
            &sphCloud::densitySweepOf<Kernel, Diffusion::pairTerm>,           \
            &sphCloud::forceSweepOf<Kernel, Diffusion::pairTerm>,             \
            &sphCloud::shepardSweep<Kernel>,                                  \
            nullptr                                                           \
        }                                                                     \
    );

#define makeSphDensityRates(Transport, Form)                                  \
    rates.insert                                                              \
    (                                                                         \
        word(Transport::typeName) + ':' + Form::typeName,                     \
        &sphCloud::densityRatesFromSums<Transport, Form>                      \
    );


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::sphCloud::sweepFunctions Foam::sphCloud::selectSweeps() const
{
    using namespace sphKernels;

    HashTable<sweepFunctions> table;

    makeSphSweeps(cubicSpline, noDensityDiffusion);
    makeSphSweeps(cubicSpline, molteniColagrossi);
    makeSphSweeps(cubicSpline, deltaSPH);
    makeSphSweeps(wendlandC2, noDensityDiffusion);
    makeSphSweeps(wendlandC2, molteniColagrossi);
    makeSphSweeps(wendlandC2, deltaSPH);

    // Any other kernel: through its virtual functions
    makeSphSweeps(sphKernel, noDensityDiffusion);
    makeSphSweeps(sphKernel, molteniColagrossi);
    makeSphSweeps(sphKernel, deltaSPH);

    const word diffusion(diffusion_->type());
    auto iter = table.cfind(kernel_->type() + ':' + diffusion);
    if (!iter.found())
    {
        iter = table.cfind(word(sphKernel::typeName) + ':' + diffusion);
    }
    if (!iter.found())
    {
        FatalErrorInFunction
            << "no pair sweeps compiled for the density diffusion "
            << diffusion << ": add makeSphSweeps lines for it to "
            << "sphCloudSweeps.C" << abort(FatalError);
    }
    sweepFunctions sweeps(*iter);

    typedef void (sphCloud::*ratesFunction)
    (
        const label, const bool, const bool, const scalar
    );
    HashTable<ratesFunction> rates;

    using namespace transportVelocities;
    using namespace pressureGradients;
    makeSphDensityRates(noTransportVelocity, fluidDensity);
    makeSphDensityRates(noTransportVelocity, superficialDensity);
    makeSphDensityRates(xsph, fluidDensity);
    makeSphDensityRates(xsph, superficialDensity);
    makeSphDensityRates(boundedXsph, fluidDensity);
    makeSphDensityRates(boundedXsph, superficialDensity);

    const word key(transport_->type() + ':' + pressureGradient_->type());
    auto rIter = rates.cfind(key);
    if (!rIter.found())
    {
        FatalErrorInFunction
            << "no density rates compiled for " << key
            << ": add a makeSphDensityRates line for it to sphCloudSweeps.C"
            << abort(FatalError);
    }
    sweeps.densityRates = *rIter;

    return sweeps;
}


// ************************************************************************* //
