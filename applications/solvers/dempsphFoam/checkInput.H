/*---------------------------------------------------------------------------*\
  =========                 |
  \\      /  F ield         | dempsphFoam: DEM-SPH particle solver
   \\    /   O peration     | built on OpenFOAM
    \\  /    A nd           |
     \\/     M anipulation  |
\*---------------------------------------------------------------------------*/
// Bad input ends in a fatal error naming the file and the entry, not in a
// floating-point trap with a stack trace:
// - while the case is set up, an overflowing number (rho0 1e999;) is read
//   as a bad token (OpenFOAM's parser then names the file and line)
//   instead of trapping inside strtod; the trap is restored before the
//   time loop (dempsphFoam.C)
// - writeInterval of system/controlDict is checked before Time divides
//   by it
const int fpeTraps = fegetexcept();
fedisableexcept(FE_OVERFLOW);
{
    const fileName controlDictFile
    (
        args.path()/"system"/Time::controlDictName
    );
    IFstream is(controlDictFile);
    if (is.good())
    {
        const dictionary controls(is);
        const word wc
        (
            controls.lookupOrDefault<word>("writeControl", "timeStep")
        );
        const scalar wi = controls.get<scalar>("writeInterval");
        if (!(wi > 0) || !std::isfinite(wi))
        {
            FatalIOErrorInFunction(controls)
                << "entry 'writeInterval' of " << controlDictFile
                << " must be a number > 0 (writeControl " << wc
                << "), got " << wi << exit(FatalIOError);
        }
    }
}

// ************************************************************************* //
