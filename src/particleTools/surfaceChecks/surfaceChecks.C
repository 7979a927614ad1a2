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

#include "surfaceChecks.H"

// * * * * * * * * * * * * * * * * Functions * * * * * * * * * * * * * * * * //

Foam::labelList Foam::surfaceChecks::degenerateFacets
(
    const triSurface& surf,
    List<string>* reasons
)
{
    const pointField& pts = surf.points();
    DynamicList<label> bad;
    DynamicList<string> why;

    forAll(surf, facei)
    {
        const labelledTri& f = surf[facei];
        if (f[0] == f[1] || f[1] == f[2] || f[2] == f[0])
        {
            bad.append(facei);
            why.append("zero area (coincident vertices)");
            continue;
        }
        const point& a = pts[f[0]];
        const point& b = pts[f[1]];
        const point& c = pts[f[2]];
        const scalar L2 =
            max(magSqr(b - a), max(magSqr(c - b), magSqr(a - c)));
        const scalar n = mag((b - a) ^ (c - a));
        if (!(L2 > 0))
        {
            bad.append(facei);
            why.append("zero area (coincident vertices)");
        }
        else if (!(n > collinearTol*L2))
        {
            bad.append(facei);
            why.append
            (
                "collinear vertices (area " + Foam::name(0.5*n)
              + ", longest edge " + Foam::name(Foam::sqrt(L2)) + ")"
            );
        }
    }

    if (reasons)
    {
        *reasons = why;
    }
    return labelList(std::move(bad));
}


void Foam::surfaceChecks::checkFacets
(
    const triSurface& surf,
    const fileName& file,
    const dictionary& dict,
    const string& what
)
{
    List<string> reasons;
    const labelList bad(degenerateFacets(surf, &reasons));
    if (bad.empty())
    {
        return;
    }

    const labelledTri& f = surf[bad[0]];
    const pointField& pts = surf.points();

    FatalIOErrorInFunction(dict)
        << what.c_str() << ": surface file " << file
        << " (keyword 'file'): facet " << bad[0]
        << " (from 0, in file order) is degenerate: " << reasons[0].c_str()
        << ", vertices " << pts[f[0]] << ' ' << pts[f[1]] << ' '
        << pts[f[2]] << nl
        << "    " << bad.size() << " degenerate facet(s) of "
        << surf.size() << " in all";
    if (bad.size() > 1)
    {
        FatalIOError<< ", the first: "
            << flatOutput(SubList<label>(bad, min(bad.size(), label(10))));
    }
    FatalIOError
        << nl << "    A facet without a normal breaks the contact and inside"
        << " tests: repair the surface (e.g. surfaceClean; surfaceCheck"
        << " lists them)" << nl
        << exit(FatalIOError);
}


Foam::label Foam::surfaceChecks::nOpenEdges(const triSurface& surf)
{
    // PrimitivePatch orders the edges used by one face last
    return surf.nEdges() - surf.nInternalEdges();
}


void Foam::surfaceChecks::checkClosed
(
    const triSurface& surf,
    const fileName& file,
    const dictionary& dict,
    const string& what
)
{
    const label nOpen = nOpenEdges(surf);

    label nNonManifold = 0;
    labelHashSet badPoints;
    if (surf.checkTopology(false, &badPoints))
    {
        for (const labelList& ef : surf.edgeFaces())
        {
            if (ef.size() > 2)
            {
                ++nNonManifold;
            }
        }
    }

    if (nOpen || nNonManifold)
    {
        FatalIOErrorInFunction(dict)
            << what.c_str() << ": surface file " << file
            << " (keyword 'file') is not closed: " << nOpen
            << " open edge(s) (used by one facet) and " << nNonManifold
            << " non-manifold edge(s) (used by more than two) of "
            << surf.nEdges() << nl
            << "    The inside test needs a closed volume: close the"
            << " surface (surfaceCheck lists the open edges)" << nl
            << exit(FatalIOError);
    }
}


// ************************************************************************* //
