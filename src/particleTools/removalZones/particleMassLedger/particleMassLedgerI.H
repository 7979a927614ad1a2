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

// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

inline void Foam::particleMassLedger::account::add(const scalar m)
{
    // Neumaier's compensated summation: the carry keeps the low-order
    // digits an addition loses, whichever operand is larger
    const scalar t = sum_ + m;
    if (mag(sum_) >= mag(m))
    {
        carry_ += (sum_ - t) + m;
    }
    else
    {
        carry_ += (m - t) + sum_;
    }
    sum_ = t;
    ++count_;
}


inline void Foam::particleMassLedger::checkIndex
(
    const label speciesi,
    const label sloti
) const
{
    #ifdef FULLDEBUG
    if (speciesi < 0 || speciesi >= species_.size())
    {
        FatalErrorInFunction
            << "species index " << speciesi << " out of range 0.."
            << species_.size() - 1 << " of " << cloudName_
            << abort(FatalError);
    }
    if (sloti < 0 || sloti >= slots_.size())
    {
        FatalErrorInFunction
            << "slot index " << sloti << " out of range 0.."
            << slots_.size() - 1 << " of " << cloudName_
            << abort(FatalError);
    }
    #endif
}


inline void Foam::particleMassLedger::recordInitial
(
    const label speciesi,
    const scalar m
)
{
    checkIndex(speciesi, 0);
    initial_[speciesi].add(m);
}


inline void Foam::particleMassLedger::recordFed
(
    const label speciesi,
    const scalar m
)
{
    checkIndex(speciesi, 0);
    fed_[speciesi].add(m);
}


inline void Foam::particleMassLedger::recordRemoved
(
    const label sloti,
    const label speciesi,
    const scalar m
)
{
    checkIndex(speciesi, sloti);
    removed_[sloti][speciesi].add(m);
}


// ************************************************************************* //
