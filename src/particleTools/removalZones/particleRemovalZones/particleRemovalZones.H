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
    Foam::particleRemovalZones

Description
    Zones of space where particles leave the simulation and are counted:
    the sink and float remove zones of a separator (SRZ, FRZ), an outlet,
    a trap.  Each zone is a particleRegion (box, cylinder, triSurface),
    read from a 'removeZones' sub-dictionary of a cloud's properties:

    \verbatim
    removeZones
    {
        SRZ
        {
            type    box;            // any particleRegion
            min     (0 0.06 -0.034);
            max     (0.4 0.085 0.124);
        }
        FRZ
        {
            type    box;
            min     (-0.2 -0.24 -0.24);
            max     (-0.005 0.24 0.24);
        }
    }
    \endverbatim

    ('removalZones' is accepted as well.)  A point belongs to the first
    zone (in dictionary order) that holds it.

    Removal slots, as a particleMassLedger books them, are the zones in
    order followed by "outOfDomain" (particles a cloud drops for leaving
    its domain box).

    The clouds flag their particles in parallel with flag(), then remove
    and book the flagged ones serially (see particleMassLedger).

SourceFiles
    particleRemovalZones.C

\*---------------------------------------------------------------------------*/

#ifndef particleRemovalZones_H
#define particleRemovalZones_H

#include "particleRegion.H"
#include "PtrList.H"
#include "wordList.H"
#include "labelList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                    Class particleRemovalZones Declaration
\*---------------------------------------------------------------------------*/

class particleRemovalZones
{
    // Private Data

        //- The zones
        PtrList<particleRegion> zones_;

        //- Bounding boxes of the zones (a cheap test before inside())
        List<boundBox> bounds_;

        //- Removal slot names: the zones, then outOfDomain
        wordList slotNames_;


    // Private Member Functions

        //- Read the zones of a removeZones dictionary
        void read(const dictionary& zonesDict, const Time& runTime);


public:

    // Static Data

        //- Name of the sub-dictionary in a cloud's properties
        static const word dictName;

        //- Accepted alternative name of the sub-dictionary
        static const word aliasName;

        //- Name of the removal slot of particles leaving the domain
        static const word outOfDomainName;


    // Constructors

        //- No zones
        particleRemovalZones();

        //- Read the optional 'removeZones' (or 'removalZones')
        //  sub-dictionary of a cloud's properties (absent: no zones)
        particleRemovalZones(const dictionary& cloudDict, const Time& runTime);

        //- No copy construct
        particleRemovalZones(const particleRemovalZones&) = delete;

        //- No copy assignment
        void operator=(const particleRemovalZones&) = delete;


    // Member Functions

        // Access

            //- Number of zones
            label size() const
            {
                return zones_.size();
            }

            //- No zones?
            bool empty() const
            {
                return zones_.empty();
            }

            //- Zone i
            const particleRegion& operator[](const label i) const
            {
                return zones_[i];
            }

            //- Zone names
            wordList names() const;

            //- Removal slots for a particleMassLedger: the zone names,
            //  then outOfDomain
            const wordList& slotNames() const
            {
                return slotNames_;
            }

            //- Slot of particles leaving the domain (= size())
            label outOfDomain() const
            {
                return zones_.size();
            }


        // Query

            //- Index of the first zone holding p, -1 if none.  Thread-safe.
            inline label zoneOf(const point& p) const;

            //- Zone of every point (-1: none), in parallel (OpenMP).
            //  \return the number of points in a zone
            label flag(const UList<point>& points, labelList& zone) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

inline Foam::label Foam::particleRemovalZones::zoneOf(const point& p) const
{
    forAll(zones_, zonei)
    {
        if (bounds_[zonei].contains(p) && zones_[zonei].inside(p))
        {
            return zonei;
        }
    }
    return -1;
}


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
