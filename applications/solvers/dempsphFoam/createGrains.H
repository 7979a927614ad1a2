/*---------------------------------------------------------------------------*\
  =========                 |
  \\      /  F ield         | dempsphFoam: DEM-SPH particle solver
   \\    /   O peration     | built on OpenFOAM
    \\  /    A nd           |
     \\/     M anipulation  |
\*---------------------------------------------------------------------------*/
// Grains: DEM spheres (demCloud, registered on Time as "grains"), created
// when constant/demProperties exists; needs 'walls' (wallList) first.
//
// Make/options:
//     EXE_INC  += -I$(DEMPSPH_SRC)/demContact/lnInclude
//                 -I$(DEMPSPH_SRC)/particleTools/lnInclude
//                 -I$(LIB_SRC)/dynamicMesh/lnInclude -I$(LIB_SRC)/surfMesh/lnInclude
//                 -I$(LIB_SRC)/meshTools/lnInclude -I$(LIB_SRC)/fileFormats/lnInclude
//                 $(COMP_OPENMP)
//     EXE_LIBS += -L$(FOAM_USER_LIBBIN) -ldemContact -lparticleTools
//                 -ldynamicMesh -lmeshTools -lsurfMesh -lfileFormats $(LINK_OPENMP)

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

// ************************************************************************* //
