/*---------------------------------------------------------------------------*\
  =========                 |
  \\      /  F ield         | dempsphFoam: DEM-SPH particle solver
   \\    /   O peration     | built on OpenFOAM
    \\  /    A nd           |
     \\/     M anipulation  |
\*---------------------------------------------------------------------------*/
// Time step: the smallest stable step of the clouds, bounded by
// controlDict's maxDeltaT and adjusted to hit the write times of
// writeControl adjustableRunTime; fixed (controlDict's deltaT) when
// adjustTimeStep is off.  DEM sub-cycles inside the step.  Function
// objects do not adjust the step (their adjustable run times count from
// the start time too): they run at their times where these are write
// times, as in the tutorials, else at the first step past them.
{
    const bool adjustTimeStep =
        runTime.controlDict().lookupOrDefault<Switch>("adjustTimeStep", true);

    scalar maxDeltaTCloud = GREAT;
    if (fluidPtr.valid())
    {
        maxDeltaTCloud = min(maxDeltaTCloud, fluidPtr->maxDeltaT());
    }
    if (grainsPtr.valid())
    {
        maxDeltaTCloud = min(maxDeltaTCloud, grainsPtr->maxDeltaT());
    }

    if (adjustTimeStep)
    {
        const scalar maxDeltaT =
            runTime.controlDict().lookupOrDefault<scalar>("maxDeltaT", GREAT);

        scalar deltaT = min(maxDeltaTCloud, maxDeltaT);

        // Write times hit exactly, as Time::adjustDeltaT does, but with the
        // next write time from the current time alone, (k + 1) writeInterval:
        // Time's own form counts from the start time, so a restarted run
        // would take other steps (at round-off) than one that never stopped
        const dictionary& cd = runTime.controlDict();
        if
        (
            cd.lookupOrDefault<word>("writeControl", "timeStep")
         == "adjustableRunTime"
        )
        {
            const scalar interval = cd.get<scalar>("writeInterval");
            const scalar t = runTime.value();
            const scalar k = std::floor(t/interval + 1e-6);
            const scalar toNextWrite = max(scalar(0), (k + 1)*interval - t);
            const scalar nSteps =
                max(scalar(1), std::round(toNextWrite/deltaT));
            if (nSteps < labelMax)
            {
                const scalar adjusted = toNextWrite/nSteps;
                deltaT =
                    adjusted >= deltaT
                  ? min(adjusted, 2*deltaT)
                  : max(adjusted, 0.2*deltaT);
            }
        }

        runTime.setDeltaT(deltaT, false);
    }
    else if (runTime.deltaTValue() > maxDeltaTCloud*(1 + SMALL))
    {
        FatalErrorInFunction
            << "deltaT " << runTime.deltaTValue() << " of "
            << runTime.controlDict().name()
            << " exceeds the stable step " << maxDeltaTCloud
            << " of the particles: set adjustTimeStep yes or a smaller deltaT"
            << exit(FatalError);
    }
}

// ************************************************************************* //
