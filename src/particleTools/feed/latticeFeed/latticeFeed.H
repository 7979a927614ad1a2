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


Class
    Foam::latticeFeed

Description
    A feed of fluid particles in chunks, the way the paper feeds its drum
    ("generated inside the drum in small chunks every 0.09 s; the size of
    the chunk sets the flow rate"): at times start, start + interval, ...
    a chunk of particles appears on the simple cubic lattice of spacing
    dx of a particleRegion, filled from the top (against gravity) down.

    The schedule is a function of time only, so a restarted run feeds
    exactly the chunks the first run would have:
    \verbatim
        t_k         = start + k interval,   k = 0, 1, ...  (t_k <= end)
        N(k)        = round(volumeFlowRate k interval / dx^3)
        chunk k     = N(k + 1) - N(k) particles
    \endverbatim
    so the fed volume follows the flow rate to within one particle.  A
    chunk is due in the step (t - deltaT, t] that holds t_k.

Usage
    In constant/sphProperties (the SPH cloud reads a 'feed' dictionary of
    such entries):
    \verbatim
    feed
    {
        inlet
        {
            region
            {
                type    box;                // any particleRegion
                min     (0.28 0.01 -0.05);
                max     (0.39 0.05 0.05);
            }
            volumeFlowRate  2.07e-3;        // m3/s
            start           1;              // s
            interval        0.09;           // s
            end             1e30;           // optional
            U               (0 -0.5 0);     // optional, initial velocity
        }
    }
    \endverbatim

SourceFiles
    latticeFeed.C

\*---------------------------------------------------------------------------*/

#ifndef latticeFeed_H
#define latticeFeed_H

#include "particleRegion.H"
#include "DynamicList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                         Class latticeFeed Declaration
\*---------------------------------------------------------------------------*/

class latticeFeed
{
    // Private Data

        //- Name (the dictionary's keyword)
        const word name_;

        //- Lattice spacing
        const scalar dx_;

        //- Volume flow rate
        scalar volumeFlowRate_;

        //- Time of the first chunk
        scalar start_;

        //- Time between chunks
        scalar interval_;

        //- No chunk after this time
        scalar end_;

        //- Initial velocity of the fed particles
        vector U_;

        //- Lattice points of the region, highest first
        pointField lattice_;


public:

    // Constructors

        //- Construct from the feed's dictionary, the lattice spacing and
        //  gravity (which sets 'top'; zero: -y is down)
        latticeFeed
        (
            const dictionary& dict,
            const Time& runTime,
            const scalar dx,
            const vector& g
        );

        //- No copy construct
        latticeFeed(const latticeFeed&) = delete;

        //- No copy assignment
        void operator=(const latticeFeed&) = delete;


    // Member Functions

        // Access

            //- Name
            const word& name() const
            {
                return name_;
            }

            //- Initial velocity of the fed particles
            const vector& U() const
            {
                return U_;
            }

            //- Volume flow rate
            scalar volumeFlowRate() const
            {
                return volumeFlowRate_;
            }

            //- Time of the first chunk
            scalar start() const
            {
                return start_;
            }

            //- Time between chunks
            scalar interval() const
            {
                return interval_;
            }

            //- Lattice points available to a chunk
            label capacity() const
            {
                return lattice_.size();
            }


        // Schedule

            //- Number of chunks due up to and including time t
            label nChunks(const scalar t) const;

            //- Particles in the first k chunks, N(k)
            label nParticles(const label k) const;

            //- Particles of chunk k
            label chunkSize(const label k) const
            {
                return nParticles(k + 1) - nParticles(k);
            }


        // Injection

            //- Append the positions of the chunks due in (t0, t1]
            //  \return the number of particles appended
            label inject
            (
                const scalar t0,
                const scalar t1,
                DynamicList<point>& positions
            ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
