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
    Foam::contactHistory

Description
    The tangential springs xi of the grains' contacts, kept between steps
    (after OpenFOAM's CollisionRecordList):

      - pair springs, one slot per neighbour-list entry (CSR rows by owner),
        keyed by the global ids of owner and partner, so that they survive
        the reordering of the storage, the rebuild of the lists, injection
        and removal (remap());
      - wall springs, nWallSlots per grain, keyed by (wall, contact normal):
        a new contact takes the spring of the old one with the same wall
        and the closest normal (cos > 1/2), so that it follows a grain
        sliding across the wall's triangles (matchWall()).

    Restart files in <time>/grains/: wallContactWall, wallContactNormal,
    wallContactXi (per grain and slot) and contactOwner, contactPartner,
    contactXi (the loaded pair springs).

SourceFiles
    contactHistory.C
    contactHistoryI.H

\*---------------------------------------------------------------------------*/

#ifndef contactHistory_H
#define contactHistory_H

#include "DynamicField.H"
#include "FixedList.H"
#include "vectorField.H"
#include "labelList.H"
#include "Time.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                       Class contactHistory Declaration
\*---------------------------------------------------------------------------*/

class contactHistory
{
public:

    //- Wall-contact slots per grain
    static const label nWallSlots = 6;

    //- Slots of one grain's wall contacts
    typedef FixedList<label, nWallSlots> wallLabels;
    typedef FixedList<vector, nWallSlots> wallVectors;
    typedef FixedList<bool, nWallSlots> wallFlags;


private:

    // Private Data

        // Pair springs (CSR rows by owner)

            //- Row offsets (size nOwners + 1)
            labelList start_;

            //- Global id of each row's owner
            labelList ownerId_;

            //- Global id of each slot's partner
            labelList partnerId_;

            //- Spring of each slot
            vectorField pairXi_;


        // Wall springs (nWallSlots per grain)

            //- Wall of each slot (-1: empty)
            DynamicList<label> wallSlotWall_;

            //- Contact normal of each slot
            DynamicField<vector> wallSlotNormal_;

            //- Spring of each slot
            DynamicField<vector> wallSlotXi_;


public:

    // Constructors

        //- Construct empty
        contactHistory() = default;


    // Member Functions

        // Storage of the grains

            //- Add the empty wall slots of a new grain
            void append();

            //- Keep the wall slots of the grains of 'order' in that order
            void gather(const labelUList& order);


        // Pair springs

            //- Springs of the neighbour slots (the lists' CSR order)
            inline vectorField& pairXi();

            //- Take the springs over to new neighbour lists (rows start,
            //  partners nbr sorted by partner id, ids the global ids of the
            //  storage, nextId above every id); parallel over the rows
            void remap
            (
                const labelUList& start,
                const labelUList& nbr,
                const labelUList& ids,
                const label nextId,
                const bool parallel
            );


        // Wall springs

            //- Slot of grain i's old contact with this wall whose normal is
            //  the closest to n (cos > 1/2) among those not yet used, or -1
            inline label matchWall
            (
                const label i,
                const label wall,
                const vector& n,
                const wallFlags& used
            ) const;

            //- Spring of slot s of grain i
            inline const vector& wallXi(const label i, const label s) const;

            //- Replace grain i's wall contacts
            inline void setWall
            (
                const label i,
                const wallLabels& wall,
                const wallVectors& normal,
                const wallVectors& xi
            );


        // Restart

            //- Read the springs of the grains folder of the start time, if
            //  present (after the grains were appended); mandatory: they
            //  must be (a folder written by a run)
            void read(const Time& runTime, const bool mandatory = false);

            //- Write the springs to <time>/grains
            bool write
            (
                const Time& runTime,
                IOstream::streamFormat fmt,
                IOstream::versionNumber ver,
                IOstream::compressionType cmp,
                const bool valid
            ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#include "contactHistoryI.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
