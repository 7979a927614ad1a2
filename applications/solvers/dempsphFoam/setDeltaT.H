/*---------------------------------------------------------------------------*\
  =========                 |
  \\      /  F ield         | dempsphFoam: DEM-SPH particle solver
   \\    /   O peration     | built on OpenFOAM
    \\  /    A nd           |
     \\/     M anipulation  |
\*---------------------------------------------------------------------------*/
// Time step: the smallest stable step of the clouds, bounded by
// controlDict's maxDeltaT; fixed (controlDict's deltaT) when
// adjustTimeStep is off.  DEM sub-cycles inside the step.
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

        runTime.setDeltaT(min(maxDeltaTCloud, maxDeltaT));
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
