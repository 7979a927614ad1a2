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

#include "sphWallForce.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(sphWallForce, 0);
    defineRunTimeSelectionTable(sphWallForce, dictionary);
}

const Foam::Enum<Foam::sphWallForce::cornerModel>
Foam::sphWallForce::cornerModelNames
({
    { cornerModel::SUM, "sum" },
    { cornerModel::ANGLE_WEIGHTED, "angleWeighted" },
});


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::sphWallForce::sphWallForce
(
    const dictionary& dict,
    const scalar dx,
    const scalar h,
    const scalar defaultD
)
:
    coeffs_
    (
        dict.optionalSubDict
        (
            dict.lookupOrDefault<word>("type", "monaghan") + "Coeffs"
        )
    ),
    corners_
    (
        cornerModelNames.lookupOrDefault("corners", dict, cornerModel::SUM)
    )
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::sphWallForce::stiffness(const scalar r) const
{
    const scalar R = range();
    if (!(r < R))
    {
        return 0;
    }
    const scalar delta = 1e-4*R;
    const scalar ra = max(r - delta, scalar(0));
    const scalar rb = r + delta;
    return max((f(ra) - f(rb))/(rb - ra), scalar(0));
}


Foam::vector Foam::sphWallForce::force
(
    const UList<wallContact>& contacts
) const
{
    vector sum(Zero);

    if (corners_ == cornerModel::SUM)
    {
        for (const wallContact& c : contacts)
        {
            sum += f(c.distance)*c.normal;
        }
        return sum;
    }

    // Nearest first (ties by position in the list, so the result does not
    // depend on anything but the contacts); a handful of contacts at most
    const label n = contacts.size();
    for (label i = 0; i < n; ++i)
    {
        const wallContact& ci = contacts[i];
        const scalar fi = f(ci.distance);
        if (fi == 0)
        {
            continue;
        }

        scalar w = 1;
        for (label j = 0; j < n; ++j)
        {
            const wallContact& cj = contacts[j];
            const bool nearer =
                cj.distance < ci.distance
             || (cj.distance == ci.distance && j < i);
            if (j != i && nearer)
            {
                const scalar cosA = ci.normal & cj.normal;
                if (cosA > 0)
                {
                    w = min(w, 1 - sqr(cosA));
                }
            }
        }
        sum += w*fi*ci.normal;
    }

    return sum;
}


// ************************************************************************* //
