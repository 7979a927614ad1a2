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

#include "wallList.H"
#include "Time.H"
#include "IOdictionary.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

const Foam::word Foam::wallList::dictName("wallProperties");


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::wallList::read(const dictionary& wallsDict, const Time& runTime)
{
    DynamicList<triSurfaceWall*> walls;

    for (const entry& e : wallsDict)
    {
        if (!e.isDict())
        {
            FatalIOErrorInFunction(wallsDict)
                << "entry '" << e.keyword() << "' in 'walls' must be a"
                << " dictionary { file \"<name>.stl\"; ... }" << nl
                << exit(FatalIOError);
        }
        walls.append(new triSurfaceWall(e.keyword(), e.dict(), runTime));
    }

    setSize(walls.size());
    forAll(walls, walli)
    {
        set(walli, walls[walli]);
    }

    updateBounds();
}


void Foam::wallList::updateBounds()
{
    bounds_ = boundBox::invertedBox;
    for (const triSurfaceWall& w : *this)
    {
        if (w.active())
        {
            bounds_.add(w.bounds());
        }
    }
    if (bounds_.empty())
    {
        bounds_ = boundBox();
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::wallList::wallList(const Time& runTime)
:
    PtrList<triSurfaceWall>(),
    bounds_()
{
    IOobject io
    (
        dictName,
        runTime.constant(),
        runTime,
        IOobject::MUST_READ,
        IOobject::NO_WRITE,
        false
    );

    if (io.typeHeaderOk<IOdictionary>(true))
    {
        const IOdictionary dict(io);
        read(dict.subDict("walls"), runTime);

        Info<< "Walls:";
        for (const triSurfaceWall& w : *this)
        {
            Info<< ' ' << w.name() << " (" << w.surface().size()
                << " triangles" << (w.moving() ? ", moving" : "") << ')';
        }
        Info<< nl << endl;
    }
}


Foam::wallList::wallList(const Time& runTime, const dictionary& wallsDict)
:
    PtrList<triSurfaceWall>(),
    bounds_()
{
    read(wallsDict, runTime);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::label Foam::wallList::findIndex(const word& name) const
{
    forAll(*this, walli)
    {
        if (operator[](walli).name() == name)
        {
            return walli;
        }
    }
    return -1;
}


bool Foam::wallList::moving() const
{
    for (const triSurfaceWall& w : *this)
    {
        if (w.moving())
        {
            return true;
        }
    }
    return false;
}


void Foam::wallList::move()
{
    for (triSurfaceWall& w : *this)
    {
        w.move();
    }
    updateBounds();
}


Foam::label Foam::wallList::findContacts
(
    const point& p,
    const scalar radius,
    DynamicList<wallContact>& out,
    const scalar fraction
) const
{
    label n = 0;
    forAll(*this, walli)
    {
        n += operator[](walli).findContacts(p, radius, walli, out, fraction);
    }
    return n;
}


Foam::scalar Foam::wallList::nearestDistance
(
    const point& p,
    const scalar radius
) const
{
    scalar d = radius;
    for (const triSurfaceWall& w : *this)
    {
        d = w.nearestDistance(p, d);
    }
    return d;
}


bool Foam::wallList::findCrossing
(
    const point& start,
    const point& end,
    wallContact& hit
) const
{
    bool found = false;
    wallContact c;
    forAll(*this, walli)
    {
        if
        (
            operator[](walli).findCrossing(start, end, walli, c)
         && (!found || c.distance < hit.distance)
        )
        {
            hit = c;
            found = true;
        }
    }
    return found;
}


void Foam::wallList::writeVTK()
{
    for (triSurfaceWall& w : *this)
    {
        w.writeVTK();
    }
}


// ************************************************************************* //
