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

#include "demIntegrator.H"

// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<class MovedTooFar, class Rebuild, class Force>
void Foam::demIntegrator::subCycle
(
    const grainFields& f,
    const label n,
    bool listsValid,
    const bool rebuild,
    const bool parallel,
    const MovedTooFar& movedTooFar,
    const Rebuild& rebuildLists,
    const Force& force,
    label& nPair,
    label& nWall
) const
{
    const label nSub = nSubCycles_;
    const scalar dt = deltaT_;
    const vector& g = f.g;

    bool moved = rebuild || !listsValid;
    nPair = 0;
    nWall = 0;

    #pragma omp parallel if(parallel)
    {
        label myPair = 0;
        label myWall = 0;

        for (label s = 0; s < nSub; ++s)
        {
            const scalar fraction = scalar(s + 1)/nSub;

            // First half kick and drift; predicted end-of-step velocities
            #pragma omp for schedule(static) reduction(||:moved)
            for (label i = 0; i < n; ++i)
            {
                const scalar invM = 1/f.mass[i];
                const scalar invI = 10/(f.mass[i]*sqr(f.d[i]));
                const vector a((f.F[i] + f.fExt[i])*invM + g);
                const vector alpha(f.T[i]*invI);

                f.Uh[i] = f.U[i] + (0.5*dt)*a;
                f.omegah[i] = f.omega[i] + (0.5*dt)*alpha;
                f.x[i] += dt*f.Uh[i];

                f.Upred[i] = f.Uh[i] + (0.5*dt)*a;
                f.omegaPred[i] = f.omegah[i] + (0.5*dt)*alpha;

                if (listsValid && !moved && movedTooFar(i, fraction))
                {
                    moved = true;
                }
            }

            const bool doRebuild = moved;
            #pragma omp barrier

            if (doRebuild)
            {
                #pragma omp single
                {
                    rebuildLists(fraction);
                    moved = false;
                    listsValid = true;
                }
            }

            // Forces, then the second half kick
            const bool last = (s == nSub - 1);
            #pragma omp for schedule(static)
            for (label i = 0; i < n; ++i)
            {
                label np = 0, nw = 0;
                force(i, dt, fraction, np, nw);
                if (last)
                {
                    myPair += np;
                    myWall += nw;
                }

                const scalar invM = 1/f.mass[i];
                const scalar invI = 10/(f.mass[i]*sqr(f.d[i]));
                f.U[i] = f.Uh[i] + (0.5*dt)*((f.F[i] + f.fExt[i])*invM + g);
                f.omega[i] = f.omegah[i] + (0.5*dt)*(f.T[i]*invI);
            }
        }

        #pragma omp atomic
        nPair += myPair;
        #pragma omp atomic
        nWall += myWall;
    }
}


// ************************************************************************* //
