/*---------------------------------------------------------------------------*\
  =========                 |
  \\      /  F ield         | dempsphFoam: DEM-SPH particle solver
   \\    /   O peration     | built on OpenFOAM
    \\  /    A nd           |
     \\/     M anipulation  |
\*---------------------------------------------------------------------------*/
// Advance one step, from t - deltaT to t: the coupling first exchanges
// the interaction forces of the state at the start of the step, then the
// fluid and the grains (which sub-cycle) advance under them
if (couplingPtr.valid())
{
    couplingPtr->update();
}
if (fluidPtr.valid())
{
    fluidPtr->evolve();
}
if (grainsPtr.valid())
{
    grainsPtr->evolve();
}

// ************************************************************************* //
