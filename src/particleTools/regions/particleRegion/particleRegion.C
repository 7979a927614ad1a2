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

#include "particleRegion.H"
#include "DynamicList.H"
#include "labelVector.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(particleRegion, 0);
    defineRunTimeSelectionTable(particleRegion, dictionary);
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::particleRegion::particleRegion
(
    const dictionary& dict,
    const Time& runTime
)
:
    time_(runTime),
    name_(dict.dictName())
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::boolList Foam::particleRegion::inside(const pointField& points) const
{
    boolList result(points.size());
    forAll(points, i)
    {
        result[i] = inside(points[i]);
    }
    return result;
}


Foam::scalar Foam::particleRegion::latticeEstimate(const scalar dx) const
{
    if (!(dx > 0))
    {
        return 0;
    }
    const vector span(bounds().span());
    scalar nBox = 1;
    for (direction d = 0; d < 3; ++d)
    {
        nBox *= max(scalar(0), std::floor(span[d]/dx + 1e-9));
    }
    return min(nBox, volume()/pow3(dx));
}


Foam::pointField Foam::particleRegion::lattice(const scalar dx) const
{
    if (!(dx > 0))
    {
        FatalErrorInFunction
            << "lattice spacing must be > 0, got " << dx
            << " (region " << name_ << ')'
            << exit(FatalError);
    }

    const boundBox bb(bounds());
    const vector span(bb.span());

    // Lattice cells whose centre lies within the box: the small tolerance
    // keeps an exact multiple of dx (0.2/0.02) from losing its last layer
    // to round-off
    labelVector n;
    for (direction d = 0; d < 3; ++d)
    {
        n[d] = max(label(0), label(std::floor(span[d]/dx + 1e-9)));
    }

    const scalar nTotal = scalar(n.x())*scalar(n.y())*scalar(n.z());
    if (nTotal > 1e9)
    {
        FatalErrorInFunction
            << "region " << name_ << " of size " << span
            << " would need " << nTotal << " lattice points at spacing "
            << dx << exit(FatalError);
    }

    pointField candidates(n.x()*n.y()*n.z());
    label i = 0;
    for (label k = 0; k < n.z(); ++k)
    {
        for (label j = 0; j < n.y(); ++j)
        {
            for (label l = 0; l < n.x(); ++l)
            {
                candidates[i++] =
                    bb.min()
                  + dx*vector(l + 0.5, j + 0.5, k + 0.5);
            }
        }
    }

    const boolList in(inside(candidates));

    DynamicList<point> result(candidates.size());
    forAll(candidates, i)
    {
        if (in[i])
        {
            result.append(candidates[i]);
        }
    }

    return pointField(std::move(result));
}


// ************************************************************************* //
