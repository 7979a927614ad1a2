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

Namespace
    Foam::surfaceChecks

Description
    Checks of a triangulated surface read from a file, each ending in a
    FatalIOError on the dictionary that named the file, with the file, the
    entry and the reason:

    - checkFacets: a degenerate facet (zero area: two vertices that are the
      same point after the reader merged them; or three collinear
      vertices, |(b - a)^(c - a)| <= 1e-10 times the longest edge squared)
      has no normal.  A wall's contact normal, a particle's distance sign
      and calcInside's ray test all use the facet normal, so such a facet
      can launch particles or let them through.  It is refused, not
      dropped with a warning: a collinear sliver lies along its
      neighbours' edges, and without it those edges are open (a crack the
      contact search does not see as a wall end but particles can leak
      through); either way the export is wrong and must be repaired where
      it was made (or with surfaceClean; surfaceCheck lists the same
      facets).  The message gives the facet index (from 0, in file order,
      as the STL reader keeps it), its vertices and the reason, the total
      count, and the first few other indices.

    - checkClosed: a surface that must enclose a volume (a region filled
      with particles, an inside test) must be closed: every edge shared by
      exactly two facets.  Open edges (used by one facet:
      PrimitivePatch's boundary edges, nEdges() - nInternalEdges()) and
      non-manifold edges (more than two, PrimitivePatch::checkTopology)
      are counted and refused.

SourceFiles
    surfaceChecks.C

\*---------------------------------------------------------------------------*/

#ifndef surfaceChecks_H
#define surfaceChecks_H

#include "triSurface.H"
#include "dictionary.H"
#include "fileName.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace surfaceChecks
{

//- Relative tolerance of the collinear test: |(b - a)^(c - a)| <= tol L^2
constexpr scalar collinearTol = 1e-10;

//- Indices of the degenerate facets of surf (with the reason of each)
labelList degenerateFacets
(
    const triSurface& surf,
    List<string>* reasons = nullptr
);

//- FatalIOError on dict if surf has a degenerate facet; what names the
//  owner in the message (e.g. "wall 'tank'")
void checkFacets
(
    const triSurface& surf,
    const fileName& file,
    const dictionary& dict,
    const string& what
);

//- Number of open edges (used by one facet) of surf
label nOpenEdges(const triSurface& surf);

//- FatalIOError on dict if surf is not closed (open or non-manifold
//  edges)
void checkClosed
(
    const triSurface& surf,
    const fileName& file,
    const dictionary& dict,
    const string& what
);

} // End namespace surfaceChecks
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
