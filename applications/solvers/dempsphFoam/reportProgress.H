/*---------------------------------------------------------------------------*\
  =========                 |
  \\      /  F ield         | dempsphFoam: DEM-SPH particle solver
   \\    /   O peration     | built on OpenFOAM
    \\  /    A nd           |
     \\/     M anipulation  |
\*---------------------------------------------------------------------------*/
// Progress block (or, with briefProgress, one line): simulated time,
// time step, particles per cloud, wall time and the estimated time left
{
    label i = 0;
    if (fluidPtr.valid())
    {
        cloudSizes[i++].second() = fluidPtr->size();
    }
    if (grainsPtr.valid())
    {
        cloudSizes[i++].second() = grainsPtr->size();
    }
    progress.report(Info, cloudSizes, briefProgress);
}

// ************************************************************************* //
