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

#include "monaghanKajtarWallForce.H"
#include "mathematicalConstants.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace wallForces
{
    defineTypeNameAndDebug(monaghanKajtar, 0);
    addToRunTimeSelectionTable(sphWallForce, monaghanKajtar, dictionary);
}
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::scalar Foam::wallForces::monaghanKajtar::Phi(const scalar q)
{
    if (q >= 2)
    {
        return 0;
    }
    return 1.77/32*(1 + 2.5*q + 2*q*q)*pow5(2 - q);
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::wallForces::monaghanKajtar::monaghanKajtar
(
    const dictionary& dict,
    const scalar dx,
    const scalar h,
    const scalar defaultD
)
:
    sphWallForce(dict, dx, h, defaultD),
    K_(coeffs_.lookupOrDefault<scalar>("K", defaultD)),
    h_(coeffs_.lookupOrDefault<scalar>("h", h)),
    table_(),
    invStep_(0)
{
    if (!(K_ > 0))
    {
        FatalIOErrorInFunction(coeffs_)
            << "entry 'K' must be > 0, got " << K_ << exit(FatalIOError);
    }
    if (!(h_ > 0))
    {
        FatalIOErrorInFunction(coeffs_)
            << "entry 'h' must be > 0, got " << h_ << exit(FatalIOError);
    }

    // f(d) = 2 pi K d/dx^2 I(d), I(d) = int_d^{2h} Phi(r/h)/r^2 dr, by
    // the midpoint rule on a grid fine enough for the 1/r^2 near contact
    // (I(d) ~ Phi(0)/d, so f stays finite: f(0) = 2 pi Phi(0) K/dx^2)
    const label nTable = 2000;
    const label nSub = 50;
    const scalar R = 2*h_;
    const scalar step = R/nTable;
    const scalar c = constant::mathematical::twoPi*K_/sqr(dx);
    invStep_ = 1/step;
    table_.setSize(nTable + 1);
    table_[nTable] = 0;

    // Backwards from the support, I accumulated interval by interval
    scalar I = 0;
    for (label i = nTable - 1; i >= 0; --i)
    {
        const scalar d0 = i*step;
        const scalar sub = step/nSub;
        for (label k = 0; k < nSub; ++k)
        {
            const scalar r = d0 + (k + 0.5)*sub;
            I += Phi(r/h_)/sqr(r)*sub;
        }
        table_[i] = i ? c*d0*I : c*Phi(0);
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::wallForces::monaghanKajtar::writeInfo(Ostream& os) const
{
    os  << type() << " K " << K_ << ", h " << h_ << ", range " << range()
        << ", f(0) " << table_[0] << ", corners "
        << cornerModelNames[corners_];
}


// ************************************************************************* //
