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

Description
    Contact forces and torques of the grains: particle-particle contacts
    from the Verlet lists, particle-wall contacts from the walls.  One
    pass per grain gathers all its contacts (no write to other grains:
    thread-count independent); each law is odd in the pair, so the two
    grains of a contact get exactly opposite forces.

\*---------------------------------------------------------------------------*/

#include "demCloud.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::demCloud::particleForce
(
    const label i,
    const scalar dt,
    const scalar fraction,
    label& nPair,
    label& nWall
)
{
    const contactPropertyTable& pairs = *pairs_;
    const normalContactModel& normal = *normal_;
    const dampingModel& damping = *damping_;
    const tangentialContactModel& tangential = *tangential_;
    const rollingResistanceModel& rolling = *rolling_;
    const bool hasRolling = rolling.active();
    const bool hasWalls = walls_.size() > 0;
    const labelList& nbrStart = lists_.start();
    const labelList& nbr = lists_.neighbours();
    vectorField& pairXi = history_.pairXi();

    {
        const point& xi = x_[i];
        const scalar Ri = 0.5*d_[i];
        const scalar mi = mass_[i];
        const label si = species_[i];

        const scalar Ii = 0.1*mi*sqr(d_[i]);

        vector Fi(Zero);
        vector Ti(Zero);
        contactPair c;
        c.deltaT = dt;

        // Particle-particle contacts, in the order of the partners' ids
        for (label k = nbrStart[i]; k < nbrStart[i + 1]; ++k)
        {
            const label j = nbr[k];
            const vector r(xi - x_[j]);
            const scalar Rj = 0.5*d_[j];
            const scalar sumR = Ri + Rj;
            const scalar dSqr = magSqr(r);

            if (dSqr >= sqr(sumR))
            {
                pairXi[k] = Zero;
                continue;
            }

            // (sqrt may round a touching pair to zero overlap)
            const scalar dist = sqrt(dSqr);
            if (dist >= sumR || dist <= 0)
            {
                pairXi[k] = Zero;
                continue;
            }
            ++nPair;

            c.delta = sumR - dist;
            c.normal = r/dist;

            // Contact point in the middle of the overlap
            const scalar armI = Ri - 0.5*c.delta;
            const scalar armJ = Rj - 0.5*c.delta;
            c.vRel =
                (Upred_[i] - Upred_[j])
              - ((armI*omegaPred_[i] + armJ*omegaPred_[j]) ^ c.normal);
            c.dsRel =
                dt
               *(
                    (Uh_[i] - Uh_[j])
                  - ((armI*omegah_[i] + armJ*omegah_[j]) ^ c.normal)
                );

            c.Rstar = Ri*Rj/sumR;
            c.mstar = mi*mass_[j]/(mi + mass_[j]);

            const contactPropertyTable::pairProperties& p =
                pairs(si, species_[j]);
            c.Estar = p.Estar;
            c.Gstar = p.Gstar;
            c.alpha = p.alpha;
            c.mu = p.mu;

            const scalar Fe = normal.force(c);
            const scalar Fn = max(Fe + damping.force(c, Fe), scalar(0));
            const vector Ft(tangential.force(c, Fn, pairXi[k]));

            Fi += Fn*c.normal + Ft;
            Ti -= armI*(c.normal ^ Ft);

            if (hasRolling)
            {
                const scalar Ij = 0.1*mass_[j]*sqr(d_[j]);
                c.omegaRel = omegaPred_[i] - omegaPred_[j];
                c.Istar = Ii*Ij/(Ii + Ij);
                Ti += rolling.torque(c, Fn);
            }
        }

        // Particle-wall contacts
        if (hasWalls)
        {
            static thread_local DynamicList<wallContact> wc;
            wc.clear();

            // Candidate triangles of the Verlet lists, wall by wall
            const labelUList& candWall = lists_.wallCandidateWall();
            const labelUList& candFace = lists_.wallCandidateFace();
            const label cEnd = lists_.wallCandidateStart()[i + 1];
            for (label k = lists_.wallCandidateStart()[i]; k < cEnd; )
            {
                const label walli = candWall[k];
                label kEnd = k + 1;
                while (kEnd < cEnd && candWall[kEnd] == walli)
                {
                    ++kEnd;
                }
                walls_[walli].findContacts
                (
                    xi, Ri, walli,
                    SubList<label>(candFace, kEnd - k, k),
                    wc, fraction
                );
                k = kEnd;
            }

            const label nSlots = contactHistory::nWallSlots;
            contactHistory::wallLabels newWall(-1);
            contactHistory::wallVectors newNormal(Zero);
            contactHistory::wallVectors newXi(Zero);
            contactHistory::wallFlags used(false);
            label nNew = 0;

            for (const wallContact& w : wc)
            {
                if (w.distance >= Ri)
                {
                    continue;
                }
                ++nWall;

                // History: the old contact with the same wall and the
                // closest normal (follows the grain across triangles)
                vector xiW(Zero);
                const label best = history_.matchWall(i, w.wall, w.normal, used);
                if (best >= 0)
                {
                    used[best] = true;
                    xiW = history_.wallXi(i, best);
                }

                c.delta = Ri - w.distance;
                c.normal = w.normal;
                const vector arm(-w.distance*w.normal);
                c.vRel = Upred_[i] + (omegaPred_[i] ^ arm) - w.velocity;
                c.dsRel = dt*(Uh_[i] + (omegah_[i] ^ arm) - w.velocity);
                c.Rstar = Ri;
                c.mstar = mi;

                const contactPropertyTable::pairProperties& p =
                    pairs(si, wallMaterial_[w.wall]);
                c.Estar = p.Estar;
                c.Gstar = p.Gstar;
                c.alpha = p.alpha;
                c.mu = p.mu;

                const scalar Fe = normal.force(c);
                const scalar Fn = max(Fe + damping.force(c, Fe), scalar(0));
                const vector Ft(tangential.force(c, Fn, xiW));

                Fi += Fn*c.normal + Ft;
                Ti += arm ^ Ft;

                if (hasRolling)
                {
                    c.omegaRel = omegaPred_[i] - walls_[w.wall].omega();
                    c.Istar = Ii;
                    Ti += rolling.torque(c, Fn);
                }

                if (nNew < nSlots)
                {
                    newWall[nNew] = w.wall;
                    newNormal[nNew] = w.normal;
                    newXi[nNew] = xiW;
                    ++nNew;
                }
            }

            history_.setWall(i, newWall, newNormal, newXi);
        }

        F_[i] = Fi;
        T_[i] = Ti;
    }
}


// ************************************************************************* //
