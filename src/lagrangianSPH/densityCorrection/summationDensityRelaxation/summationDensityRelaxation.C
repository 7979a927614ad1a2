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

#include "summationDensityRelaxation.H"
#include "checkKeywords.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::summationDensityRelaxation::summationDensityRelaxation
(
    const dictionary& dict,
    const sphKernel& kernel,
    const scalar dx
)
:
    timeScale_(0),
    maxOffset_(0.1),
    minFluidFraction_(0.95),
    latticeKernelSum_(1)
{
    if (!dict.found("densityRelaxation"))
    {
        return;
    }

    const dictionary& rDict = dict.subDict("densityRelaxation");
    checkKeywords
    (
        rDict,
        "densityRelaxation",
        wordList({"timeScale", "maxCentroidOffset", "minFluidFraction"})
    );
    if (!rDict.found("timeScale"))
    {
        FatalIOErrorInFunction(dict)
            << "entry 'densityRelaxation/timeScale' is missing (s, well"
            << " above the acoustic period L/c of the fluid)"
            << exit(FatalIOError);
    }
    timeScale_ = rDict.get<scalar>("timeScale");
    maxOffset_ = rDict.lookupOrDefault<scalar>("maxCentroidOffset", 0.1);
    minFluidFraction_ =
        rDict.lookupOrDefault<scalar>("minFluidFraction", 0.95);
    if (!(timeScale_ > 0))
    {
        FatalIOErrorInFunction(dict)
            << "entry 'densityRelaxation/timeScale' must be > 0, got "
            << timeScale_ << exit(FatalIOError);
    }
    if (!(maxOffset_ > 0 && maxOffset_ <= 1))
    {
        FatalIOErrorInFunction(dict)
            << "entry 'densityRelaxation/maxCentroidOffset' must be in"
            << " (0, 1], got " << maxOffset_ << exit(FatalIOError);
    }
    if (!(minFluidFraction_ >= 0 && minFluidFraction_ < 1))
    {
        FatalIOErrorInFunction(dict)
            << "entry 'densityRelaxation/minFluidFraction' must be in"
            << " [0, 1), got " << minFluidFraction_ << exit(FatalIOError);
    }

    // The kernel summed over the initial lattice
    const scalar support = kernel.support();
    const label nc = label(support/dx) + 1;
    scalar sum = 0;
    for (label a = -nc; a <= nc; ++a)
    {
        for (label b = -nc; b <= nc; ++b)
        {
            for (label c = -nc; c <= nc; ++c)
            {
                const scalar r = dx*Foam::sqrt(scalar(a*a + b*b + c*c));
                if (r < support)
                {
                    sum += kernel.W(r);
                }
            }
        }
    }
    latticeKernelSum_ = sum*pow3(dx);
}


// ************************************************************************* //
