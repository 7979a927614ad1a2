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

#include "mindlin.H"
#include "checkKeywords.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace tangentialContactModels
{
    defineTypeNameAndDebug(mindlin, 0);
    addToRunTimeSelectionTable(tangentialContactModel, mindlin, dictionary);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::tangentialContactModels::mindlin::mindlin(const dictionary& dict)
:
    tangentialContactModel(dict, typeName),
    damping_(coeffDict_.lookupOrDefault<Switch>("damping", true))
{
    checkModelCoeffs(dict, typeName, wordList({"damping"}));
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::vector Foam::tangentialContactModels::mindlin::force
(
    const contactPair& c,
    const scalar Fn,
    vector& xi
) const
{
    const vector& n = c.normal;

    // Keep the spring in the tangent plane as the contact rolls round,
    // preserving its length
    const scalar xiMagSqr = magSqr(xi);
    if (xiMagSqr > 0)
    {
        xi -= (xi & n)*n;
        const scalar inPlaneSqr = magSqr(xi);
        if (inPlaneSqr > 0)
        {
            xi *= sqrt(xiMagSqr/inPlaneSqr);
        }
    }

    // Tangential relative motion over the step
    xi += c.dsRel - (c.dsRel & n)*n;

    const scalar kt = 8*c.Gstar*sqrt(c.Rstar*c.delta);

    vector Ft(-kt*xi);
    if (damping_)
    {
        const vector vt(c.vRel - (c.vRel & n)*n);
        Ft -= (c.alpha*sqrt(c.mstar*kt))*vt;
    }

    // Coulomb limit: slide, with the spring at the limit
    const scalar FtMax = c.mu*mag(Fn);
    const scalar FtMagSqr = magSqr(Ft);
    if (FtMagSqr > sqr(FtMax))
    {
        if (FtMax > 0)
        {
            Ft *= FtMax/sqrt(FtMagSqr);
            xi = -Ft/kt;
        }
        else
        {
            Ft = Zero;
            xi = Zero;
        }
    }

    return Ft;
}


// ************************************************************************* //
