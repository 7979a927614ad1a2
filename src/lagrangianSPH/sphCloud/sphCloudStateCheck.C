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

#include "sphCloud.H"


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::label Foam::sphCloud::findBadParticle(const scalar dtHalf) const
{
    return stateCheck_.firstBadAfterStep
    (
        positions_, U_, rho_, eps_, sux_.cdata(), suy_.cdata(), suz_.cdata(),
        dxsphNew_, dtHalf, eos_.rho0(), parallel()
    );
}


void Foam::sphCloud::checkStart() const
{
    // The state handed to evolve(): the coupling's eps and fInt included
    const scalar rho0 = eos_.rho0();
    const label bad = stateCheck_.firstBadAtStart
    (
        positions_, U_, rho_, eps_, fInt_, rho0, parallel()
    );

    if (bad >= 0)
    {
        const string written
        (
            lastGoodStateWritten
            (
                time_.timeName(time_.value() - time_.deltaTValue())
            )
        );

        FatalErrorInFunction
            << "fluid particle id " << ids_[bad] << " has a non-physical"
            << " state at the start of the step to time " << time_.timeName()
            << ": position " << positions_[bad] << ", U " << U_[bad]
            << ", rho/(eps rho0) " << rho_[bad]/(eps_[bad]*rho0) << ", eps "
            << eps_[bad] << ", fInt " << fInt_[bad] << nl
            << "    (allowed densityRange " << stateCheck_.min() << ' '
            << stateCheck_.max() << "); that state, time "
            << time_.timeName(time_.value() - time_.deltaTValue())
            << written.c_str() << exit(FatalError);
    }
}


Foam::string Foam::sphCloud::lastGoodStateWritten(const word& lastGood) const
{
    // The solver's handler writes the whole case at the start of the step
    // (the grains advance after the fluid, so they too are still there)
    if (onNonPhysicalState_)
    {
        onNonPhysicalState_();
        return ", is written to " + time_.path()/lastGood;
    }
    return ", is not written (no handler: see onNonPhysicalState)";
}


void Foam::sphCloud::failStep(const label bad, const scalar dt)
{
    const scalar dtHalf = 0.5*dt;
    const scalar rhoNew = rho_[bad];
    const vector UNew(U_[bad] + dtHalf*newAcceleration(bad));
    const point xNew(positions_[bad]);

    // Undo the drifts, the density update and the first kick: the state
    // at t - deltaT
    const label n = size();
    for (label i = 0; i < n; ++i)
    {
        positions_[i] -=
            dtHalf*(U_[i] + dxsphNew_[i]) + dtHalf*(U_[i] + dxsph_[i]);
        rho_[i] -= dt*drhodt_[i];
        U_[i] -= dtHalf*dUdt_[i];
        p_[i] = eos_.p(rho_[i], eps_[i]);
    }

    const word lastGood(time_.timeName(time_.value() - dt));
    const string written(lastGoodStateWritten(lastGood));

    FatalErrorInFunction
        << "fluid particle id " << ids_[bad] << " has a non-physical state"
        << " at time " << time_.timeName() << ": position " << xNew
        << ", U " << UNew << ", rho/(eps rho0) "
        << rhoNew/(eps_[bad]*eos_.rho0())
        << " (allowed densityRange " << stateCheck_.min() << ' '
        << stateCheck_.max() << ")" << nl
        << "    the state of the last good step, time " << lastGood
        << written.c_str() << nl
        << "    reduce the time step (timeStep coefficients, maxDeltaT)"
        << " or check the walls and the initial fluid"
        << exit(FatalError);
}


// ************************************************************************* //
