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

#include "contactPropertyTable.H"
#include "checkKeywords.H"
#include "DynamicList.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::contactPropertyTable::contactPropertyTable
(
    const UList<demMaterial>& materials,
    const dictionary& dict,
    const normalContactModel& normal,
    const dampingModel& damping
)
:
    n_(materials.size()),
    table_(n_*n_)
{
    auto index = [&](const word& name, const dictionary& d)
    {
        forAll(materials, i)
        {
            if (materials[i].name() == name)
            {
                return label(i);
            }
        }
        wordList names(materials.size());
        forAll(materials, i)
        {
            names[i] = materials[i].name();
        }
        FatalIOErrorInFunction(d)
            << "unknown material '" << name << "' in entry 'materials';"
            << " the materials are " << names << nl
            << exit(FatalIOError);
        return label(-1);
    };

    for (label i = 0; i < n_; ++i)
    {
        for (label j = 0; j < n_; ++j)
        {
            const demMaterial& a = materials[i];
            const demMaterial& b = materials[j];
            pairProperties& p = table_[i*n_ + j];
            p.Estar =
                1/((1 - sqr(a.nu()))/a.E() + (1 - sqr(b.nu()))/b.E());
            p.Gstar = 1/((2 - a.nu())/a.G() + (2 - b.nu())/b.G());
            p.e = 0.5*(a.e() + b.e());
            p.mu = 0.5*(a.mu() + b.mu());
        }
    }

    // Explicit pair values
    const dictionary* interPtr = dict.findDict("interactions");
    if (interPtr)
    {
        for (const entry& ent : *interPtr)
        {
            if (!ent.isDict())
            {
                FatalIOErrorInFunction(*interPtr)
                    << "entry '" << ent.keyword() << "' of 'interactions'"
                    << " must be a dictionary { materials (a b); e ..;"
                    << " mu ..; }" << nl << exit(FatalIOError);
            }
            const dictionary& d = ent.dict();
            checkKeywords
            (
                d,
                "interactions/" + ent.keyword(),
                wordList({"materials", "e", "mu"})
            );
            const wordList pair(d.get<wordList>("materials"));
            if (pair.size() != 2)
            {
                FatalIOErrorInFunction(d)
                    << "entry 'materials' must name two materials, got "
                    << pair << nl << exit(FatalIOError);
            }
            const label i = index(pair[0], d);
            const label j = index(pair[1], d);
            for (pairProperties* p : {&table_[i*n_ + j], &table_[j*n_ + i]})
            {
                p->e = d.lookupOrDefault<scalar>("e", p->e);
                p->mu = d.lookupOrDefault<scalar>("mu", p->mu);
                if (!(p->e > 0 && p->e <= 1) || p->mu < 0)
                {
                    FatalIOErrorInFunction(d)
                        << "entries 'e' in (0, 1] and 'mu' >= 0 expected,"
                        << " got e " << p->e << ", mu " << p->mu << nl
                        << exit(FatalIOError);
                }
            }
        }
    }

    // Damping coefficient of each distinct restitution: it depends on
    // the restitution only, not on the sizes, masses or moduli
    DynamicList<scalar> eDone, alphaDone;
    for (pairProperties& p : table_)
    {
        label k = eDone.find(p.e);
        if (k < 0)
        {
            eDone.append(p.e);
            alphaDone.append(damping.alpha(p.e, normal));
            k = eDone.size() - 1;
        }
        p.alpha = alphaDone[k];
    }
}


// ************************************************************************* //
