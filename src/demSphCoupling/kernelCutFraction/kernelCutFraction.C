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

#include "kernelCutFraction.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::kernelCutFraction::kernelCutFraction()
:
    support_(0),
    invStep_(0),
    gamma_()
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::kernelCutFraction::operator()(const scalar d) const
{
    if (!(d < support_))
    {
        return 0;
    }

    const scalar x = (d > 0 ? d : 0)*invStep_;
    const label k = label(x);
    if (k >= gamma_.size() - 1)
    {
        return 0;       // d within round-off of the support
    }
    const scalar t = x - k;
    return (1 - t)*gamma_[k] + t*gamma_[k + 1];
}


Foam::scalar Foam::kernelCutFraction::distance(const scalar g) const
{
    if (gamma_.empty() || !(g > 0))
    {
        return support_;
    }
    if (g >= gamma_[0])
    {
        return 0;
    }

    // gamma_ decreases: the interval k with gamma_[k] > g >= gamma_[k+1]
    label lo = 0, hi = gamma_.size() - 1;
    while (hi - lo > 1)
    {
        const label mid = (lo + hi)/2;
        if (gamma_[mid] > g)
        {
            lo = mid;
        }
        else
        {
            hi = mid;
        }
    }
    const scalar t = (gamma_[lo] - g)/(gamma_[lo] - gamma_[hi]);
    return (lo + t)/invStep_;
}


// ************************************************************************* //
