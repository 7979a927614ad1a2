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

Class
    Foam::vtkParticleWriter

Description
    Writes a particle cloud for ParaView: one VTK XML PolyData file per
    write, VTK/<name>_<timeIndex>.vtp, with one vertex per particle and
    point arrays named like the fields, and the ParaView time-series file
    VTK/<name>.vtp.series (JSON) listing every file with its time.

    Data are inline base64 (binary) through OpenFOAM's vtk::formatter, the
    sequence of src/functionObjects/lagrangian/vtkCloud.  The file index
    is the time index, which a restart continues (uniform/time).  On a
    restart the series is reloaded and the entries at or after the first
    new write (of a run that went on later, killed or not) are dropped,
    so the series stays consistent with the restarted run; it is
    rewritten under a temporary name and renamed, so a kill never leaves
    it half written.

Usage
    \verbatim
    vtkParticleWriter writer(runTime, "fluid");
    ...
    writer.open(positions);
    writer.write("U", U);
    writer.write("rho", rho);
    writer.write("id", ids);
    writer.close();
    \endverbatim

SourceFiles
    vtkParticleWriter.C
    vtkParticleWriterTemplates.C

\*---------------------------------------------------------------------------*/

#ifndef vtkParticleWriter_H
#define vtkParticleWriter_H

#include "Time.H"
#include "pointField.H"
#include "foamVtkFormatter.H"
#include "foamVtkOutputOptions.H"
#include "foamVtkSeriesWriter.H"
#include <fstream>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                      Class vtkParticleWriter Declaration
\*---------------------------------------------------------------------------*/

class vtkParticleWriter
{
    // Private Data

        //- Time (for the file name, time value and case path)
        const Time& time_;

        //- Cloud name (file prefix)
        const word name_;

        //- Output folder, <case>/VTK
        const fileName dir_;

        //- Output options (inline base64)
        vtk::outputOptions opts_;

        //- Time series of the written files
        vtk::seriesWriter series_;

        //- Open file stream
        std::ofstream os_;

        //- Formatter of the open file
        autoPtr<vtk::formatter> format_;

        //- Number of points of the open file
        label nPoints_;

        //- Name of the open file
        fileName file_;


public:

    // Constructors

        //- Construct for a cloud name
        vtkParticleWriter(const Time& runTime, const word& name);

        //- No copy construct
        vtkParticleWriter(const vtkParticleWriter&) = delete;

        //- No copy assignment
        void operator=(const vtkParticleWriter&) = delete;


    // Member Functions

        //- File name for the current time
        fileName fileNameNow() const;

        //- Series file name
        fileName seriesName() const;

        //- Begin the file of the current time with the particle positions
        void open(const UList<point>& positions);

        //- Write a point field (label, scalar or vector) of the open file
        template<class Type>
        void write(const word& fieldName, const UList<Type>& field);

        //- Finish the open file and add it to the series
        void close();
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#ifdef NoRepository
    #include "vtkParticleWriterTemplates.C"
#endif

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
