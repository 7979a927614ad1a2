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

#include "randomInRegion.H"
#include "addToRunTimeSelectionTable.H"
#include "checkKeywords.H"
#include "Random.H"
#include "mathematicalConstants.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace demInjectionModels
{
    defineTypeNameAndDebug(randomInRegion, 0);
    addToRunTimeSelectionTable(demInjectionModel, randomInRegion, dictionary);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::demInjectionModels::randomInRegion::randomInRegion
(
    const word& name,
    const dictionary& dict,
    const Time& runTime,
    const UList<demMaterial>& materials
)
:
    demInjectionModel(name, runTime),
    region_(particleRegion::New(dict.subDict("region"), runTime)),
    species_(),
    fraction_(),
    rho_(),
    dMin_(dict.get<scalar>("dMin")),
    dMax_(dict.get<scalar>("dMax")),
    U0_(dict.lookupOrDefault<vector>("U", Zero)),
    chunks_(),
    massRate_(0),
    start_(0),
    end_(0),
    seed_(dict.lookupOrDefault<label>("seed", 1)),
    maxAttempts_(dict.lookupOrDefault<label>("maxAttempts", 1000)),
    injectedMass_(0),
    injectedVolume_(),
    nEvents_(0),
    warned_(false)
{
    checkKeywords
    (
        dict,
        "injection/" + name_,
        wordList
        ({
            "type", "region", "composition", "dMin", "dMax", "U", "seed",
            "maxAttempts", "chunks", "massRate", "start", "end"
        })
    );

    if (!(dMin_ > 0) || dMax_ < dMin_)
    {
        FatalIOErrorInFunction(dict)
            << "injector '" << name_ << "': entries 'dMin' > 0 and"
            << " 'dMax' >= dMin expected, got " << dMin_ << ", " << dMax_
            << nl << exit(FatalIOError);
    }

    // Composition: material -> volume fraction
    const dictionary& comp = dict.subDict("composition");
    scalar sum = 0;
    for (const entry& e : comp)
    {
        label k = -1;
        forAll(materials, i)
        {
            if (materials[i].name() == e.keyword())
            {
                k = i;
            }
        }
        if (k < 0)
        {
            wordList names(materials.size());
            forAll(materials, i)
            {
                names[i] = materials[i].name();
            }
            FatalIOErrorInFunction(comp)
                << "injector '" << name_ << "': unknown material '"
                << e.keyword() << "' in 'composition'; the materials are "
                << names << nl << exit(FatalIOError);
        }
        if (!(materials[k].rho() > 0))
        {
            FatalIOErrorInFunction(comp)
                << "injector '" << name_ << "': material '" << e.keyword()
                << "' has no density 'rho'" << nl << exit(FatalIOError);
        }
        const scalar f = comp.get<scalar>(e.keyword());
        if (!(f > 0))
        {
            FatalIOErrorInFunction(comp)
                << "injector '" << name_ << "': volume fraction of '"
                << e.keyword() << "' must be > 0, got " << f << nl
                << exit(FatalIOError);
        }
        species_.append(k);
        fraction_.append(f);
        rho_.append(materials[k].rho());
        sum += f;
    }
    if (species_.empty())
    {
        FatalIOErrorInFunction(comp)
            << "injector '" << name_ << "': empty 'composition'" << nl
            << exit(FatalIOError);
    }
    for (scalar& f : fraction_)
    {
        f /= sum;
    }
    injectedVolume_.setSize(species_.size(), 0);

    // Rate or chunks
    if (dict.found("chunks"))
    {
        chunks_ = dict.get<List<Tuple2<scalar, scalar>>>("chunks");
    }
    else if (dict.found("massRate"))
    {
        massRate_ = dict.get<scalar>("massRate");
        start_ = dict.lookupOrDefault<scalar>("start", 0);
        end_ = dict.lookupOrDefault<scalar>("end", VGREAT);
        if (!(massRate_ >= 0) || end_ < start_)
        {
            FatalIOErrorInFunction(dict)
                << "injector '" << name_ << "': 'massRate' >= 0 and"
                << " 'end' >= 'start' expected" << nl << exit(FatalIOError);
        }
    }
    else
    {
        FatalIOErrorInFunction(dict)
            << "injector '" << name_ << "': give 'massRate' (with 'start',"
            << " 'end') or 'chunks' ((time mass) ...)" << nl
            << exit(FatalIOError);
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::demInjectionModels::randomInRegion::massDue(const scalar t) const
{
    const scalar tol = 1e-9*max(mag(time_.deltaTValue()), SMALL);
    if (chunks_.size())
    {
        scalar m = 0;
        for (const Tuple2<scalar, scalar>& c : chunks_)
        {
            if (c.first() <= t + tol)
            {
                m += c.second();
            }
        }
        return m;
    }
    return massRate_*max(min(t, end_) - start_, scalar(0));
}


void Foam::demInjectionModels::randomInRegion::inject
(
    const UList<point>& x,
    const UList<scalar>& d,
    const wallList& walls,
    DynamicList<point>& newX,
    DynamicList<scalar>& newD,
    DynamicList<label>& newSpecies
)
{
    if (massDue(time_.value()) <= injectedMass_)
    {
        return;
    }

    Random rnd(seed_ + 7919*nEvents_);
    ++nEvents_;

    // Linked-cell grid over the region (grown by the largest diameter)
    // holding the grains near it and the new ones
    scalar dLarge = dMax_;
    const boundBox rb(region_->bounds());
    boundBox bb(rb.min() - vector::uniform(2*dMax_), rb.max()
        + vector::uniform(2*dMax_));
    DynamicList<label> near;
    forAll(x, i)
    {
        if (bb.contains(x[i]))
        {
            near.append(i);
            dLarge = max(dLarge, d[i]);
        }
    }

    scalar cs = dLarge;
    labelVector n;
    for (label iter = 0; ; ++iter)
    {
        for (direction k = 0; k < 3; ++k)
        {
            n[k] = max(label(1), label(bb.span()[k]/cs) + 1);
        }
        if (scalar(n.x())*n.y()*n.z() < 8e6)
        {
            break;
        }
        cs *= 2;
    }
    labelList head(n.x()*n.y()*n.z(), -1);
    DynamicList<label> next;
    DynamicList<point> pts;
    DynamicList<scalar> dia;

    auto cellOf = [&](const point& p, labelVector& c)
    {
        for (direction k = 0; k < 3; ++k)
        {
            c[k] = min(max(label((p[k] - bb.min()[k])/cs), label(0)),
                n[k] - 1);
        }
    };
    auto add = [&](const point& p, const scalar dp)
    {
        labelVector c;
        cellOf(p, c);
        const label ci = c.x() + n.x()*(c.y() + n.y()*c.z());
        pts.append(p);
        dia.append(dp);
        next.append(head[ci]);
        head[ci] = pts.size() - 1;
    };
    auto isFree = [&](const point& p, const scalar dp)
    {
        labelVector c;
        cellOf(p, c);
        for (label k = max(c.z() - 1, 0); k <= min(c.z() + 1, n.z()-1); ++k)
        for (label j = max(c.y() - 1, 0); j <= min(c.y() + 1, n.y()-1); ++j)
        for (label i = max(c.x() - 1, 0); i <= min(c.x() + 1, n.x()-1); ++i)
        {
            for
            (
                label q = head[i + n.x()*(j + n.y()*k)];
                q >= 0;
                q = next[q]
            )
            {
                if (magSqr(p - pts[q]) < sqr(0.5*(dp + dia[q])))
                {
                    return false;
                }
            }
        }
        return true;
    };

    for (const label i : near)
    {
        add(x[i], d[i]);
    }

    static thread_local DynamicList<wallContact> wallHits;
    const scalar due = massDue(time_.value());

    while (injectedMass_ < due)
    {
        // Species furthest below its volume fraction
        scalar vSum = 0;
        for (const scalar v : injectedVolume_)
        {
            vSum += v;
        }
        label s = 0;
        scalar worst = -VGREAT;
        forAll(fraction_, k)
        {
            const scalar deficit = fraction_[k]*vSum - injectedVolume_[k];
            if (deficit > worst + SMALL*vSum)
            {
                worst = deficit;
                s = k;
            }
        }

        const scalar dp = dMin_ + (dMax_ - dMin_)*rnd.sample01<scalar>();

        bool placed = false;
        for (label attempt = 0; attempt < maxAttempts_; ++attempt)
        {
            const point p
            (
                rb.min() + cmptMultiply(rb.span(), rnd.sample01<vector>())
            );
            if (!region_->inside(p) || !isFree(p, dp))
            {
                continue;
            }
            wallHits.clear();
            if (walls.findContacts(p, 0.5*dp, wallHits))
            {
                continue;
            }
            placed = true;
            add(p, dp);
            newX.append(p);
            newD.append(dp);
            newSpecies.append(species_[s]);
            const scalar v = constant::mathematical::pi/6*pow3(dp);
            injectedVolume_[s] += v;
            injectedMass_ += rho_[s]*v;
            break;
        }

        if (!placed)
        {
            if (!warned_)
            {
                WarningInFunction
                    << "injector '" << name_ << "': no room for more grains"
                    << " in its region at t = " << time_.value() << "; "
                    << due - injectedMass_ << " kg postponed" << endl;
                warned_ = true;
            }
            break;
        }
    }
}


void Foam::demInjectionModels::randomInRegion::writeState(dictionary& dict) const
{
    dict.add("injectedMass", injectedMass_);
    dict.add("injectedVolume", injectedVolume_);
    dict.add("nEvents", nEvents_);
}


void Foam::demInjectionModels::randomInRegion::readState(const dictionary& dict)
{
    dict.readIfPresent("injectedMass", injectedMass_);
    dict.readIfPresent("nEvents", nEvents_);
    scalarList v;
    if (dict.readIfPresent("injectedVolume", v) && v.size() == species_.size())
    {
        injectedVolume_ = v;
    }
}


// ************************************************************************* //
