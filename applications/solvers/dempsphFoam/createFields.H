/*---------------------------------------------------------------------------*\
  =========                 |
  \\      /  F ield         | dempsphFoam: DEM-SPH particle solver
   \\    /   O peration     | built on OpenFOAM
    \\  /    A nd           |
     \\/     M anipulation  |
\*---------------------------------------------------------------------------*/
// Restart only from a complete time folder: one that a run left half
// written (killed during a write) is refused before any cloud reads it
writeMarker marker(runTime);
marker.check();

// Walls (constant/wallProperties; none if absent), shared by fluid and grains
wallList walls(runTime);

// Fluid: SPH particles, when constant/sphProperties exists
autoPtr<sphCloud> fluidPtr;
if
(
    IOobject
    (
        "sphProperties", runTime.constant(), runTime, IOobject::MUST_READ
    ).typeHeaderOk<IOdictionary>(true)
)
{
    Info<< "Creating SPH fluid" << endl;
    fluidPtr.reset(new sphCloud(runTime, walls));

    // A non-physical state stops the run with the state at the start of
    // the step restored: the whole case is written at that time, so that a
    // restart from latestTime continues from it
    fluidPtr->onNonPhysicalState
    (
        [&runTime, &marker]{ writeLastGoodState(runTime, &marker); }
    );
}

// Grains: DEM spheres, when constant/demProperties exists
autoPtr<demCloud> grainsPtr;
if
(
    IOobject
    (
        "demProperties", runTime.constant(), runTime, IOobject::MUST_READ
    ).typeHeaderOk<IOdictionary>(true)
)
{
    Info<< "Creating DEM grains" << endl;
    grainsPtr.reset(new demCloud(runTime, walls));
}

if (!fluidPtr.valid() && !grainsPtr.valid())
{
    FatalErrorInFunction
        << "Case " << runTime.path() << " has no particles:" << nl
        << "    neither " << runTime.constant()/"sphProperties"
        << " nor " << runTime.constant()/"demProperties" << " was found"
        << exit(FatalError);
}

// Two-way coupling, when both clouds exist and
// constant/couplingProperties is given
autoPtr<demSphCoupling> couplingPtr;
if
(
    IOobject
    (
        "couplingProperties", runTime.constant(), runTime, IOobject::MUST_READ
    ).typeHeaderOk<IOdictionary>(true)
)
{
    if (!fluidPtr.valid() || !grainsPtr.valid())
    {
        FatalErrorInFunction
            << runTime.constant()/"couplingProperties"
            << " needs both constant/sphProperties and constant/demProperties"
            << exit(FatalError);
    }
    Info<< "Creating DEM-SPH coupling" << endl;
    couplingPtr.reset(new demSphCoupling(runTime, fluidPtr(), grainsPtr()));
}

// Progress report: particles per cloud at each write
List<Tuple2<word, label>> cloudSizes;
if (fluidPtr.valid())
{
    cloudSizes.append(Tuple2<word, label>(fluidPtr->name(), 0));
}
if (grainsPtr.valid())
{
    cloudSizes.append(Tuple2<word, label>(grainsPtr->name(), 0));
}
runProgress progress(runTime);

// ************************************************************************* //
