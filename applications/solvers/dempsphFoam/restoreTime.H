/*---------------------------------------------------------------------------*\
  =========                 |
  \\      /  F ield         | dempsphFoam: DEM-SPH particle solver
   \\    /   O peration     | built on OpenFOAM
    \\  /    A nd           |
     \\/     M anipulation  |
\*---------------------------------------------------------------------------*/
// A restart continues from the exact time of the state it reads: the time
// folder's name is rounded to timePrecision, uniform/time keeps the value
// to full precision.  With it the times of the steps, and every event tied
// to a time (damping, walls removed, feed chunks, write times), are those
// of the run that never stopped.
{
    IOdictionary timeDict
    (
        IOobject
        (
            "time",
            runTime.timeName(),
            "uniform",
            runTime,
            IOobject::READ_IF_PRESENT,
            IOobject::NO_WRITE,
            false
        )
    );
    scalar value = 0;
    if (timeDict.readIfPresent("value", value) && value != runTime.value())
    {
        runTime.setTime(value, runTime.timeIndex());
    }
}

// ************************************************************************* //
