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

#include "particleFront.H"
#include "sphCloud.H"
#include "demCloud.H"
#include "addToRunTimeSelectionTable.H"
#include <algorithm>

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace functionObjects
{
    defineTypeNameAndDebug(particleFront, 0);
    addToRunTimeSelectionTable(functionObject, particleFront, dictionary);
}
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

bool Foam::functionObjects::particleFront::distances()
{
    dist_.clear();

    if (time_.foundObject<demCloud>(cloudName_))
    {
        const demCloud& c = time_.lookupObject<demCloud>(cloudName_);
        const pointField& x = c.positions();
        const scalarField& d = c.d();
        forAll(x, i)
        {
            dist_.append(((x[i] - origin_) & direction_) + 0.5*d[i]);
        }
        return true;
    }
    if (time_.foundObject<sphCloud>(cloudName_))
    {
        const sphCloud& c = time_.lookupObject<sphCloud>(cloudName_);
        const pointField& x = c.positions();
        const scalar offset = 0.5*c.dx();
        forAll(x, i)
        {
            dist_.append(((x[i] - origin_) & direction_) + offset);
        }
        return true;
    }
    return false;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::functionObjects::particleFront::particleFront
(
    const word& name,
    const Time& runTime,
    const dictionary& dict
)
:
    timeFunctionObject(name, runTime),
    writeFile(time_, name, typeName, dict),
    cloudName_("grains"),
    direction_(1, 0, 0),
    origin_(Zero),
    quantile_(1),
    dist_()
{
    read(dict);

    writeHeader(file(), "Front of cloud " + cloudName_ + " along "
        + Foam::name(direction_) + " from " + Foam::name(origin_));
    writeCommented(file(), "Time");
    writeTabbed(file(), "front");
    writeTabbed(file(), "front_q" + Foam::name(quantile_));
    writeTabbed(file(), "nParticles");
    file() << endl;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::functionObjects::particleFront::read(const dictionary& dict)
{
    timeFunctionObject::read(dict);
    writeFile::read(dict);

    cloudName_ = dict.get<word>("cloud");
    direction_ = dict.get<vector>("direction");
    if (mag(direction_) < VSMALL)
    {
        FatalIOErrorInFunction(dict)
            << "entry 'direction' must be non-zero" << exit(FatalIOError);
    }
    direction_ /= mag(direction_);
    origin_ = dict.getOrDefault<point>("origin", Zero);
    quantile_ = dict.getOrDefault<scalar>("quantile", 1);
    if (!(quantile_ > 0 && quantile_ <= 1))
    {
        FatalIOErrorInFunction(dict)
            << "entry 'quantile' must be in (0, 1], got " << quantile_
            << exit(FatalIOError);
    }
    return true;
}


bool Foam::functionObjects::particleFront::execute()
{
    return true;
}


bool Foam::functionObjects::particleFront::write()
{
    if (!distances() || dist_.empty())
    {
        return true;
    }

    const label n = dist_.size();
    const scalar front = *std::max_element(dist_.begin(), dist_.end());

    // q-quantile: the distance that a fraction q of the particles do not
    // exceed
    const label k = min(n - 1, max(label(0), label(std::ceil(quantile_*n)) - 1));
    std::nth_element(dist_.begin(), dist_.begin() + k, dist_.end());
    const scalar frontQ = dist_[k];

    if (Pstream::master())
    {
        writeCurrentTime(file());
        file() << tab << front << tab << frontQ << tab << n << endl;
    }
    return true;
}

// ************************************************************************* //
