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

#include "vtkParticleWriter.H"
#include "foamVtkOutput.H"
#include "OSspecific.H"
#include "OFstream.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::vtkParticleWriter::vtkParticleWriter
(
    const Time& runTime,
    const word& name
)
:
    time_(runTime),
    name_(name),
    dir_(runTime.globalPath()/"VTK"),
    opts_(vtk::formatType::INLINE_BASE64),
    series_(),
    os_(),
    format_(),
    nPoints_(0),
    file_()
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::fileName Foam::vtkParticleWriter::fileNameNow() const
{
    return dir_/(name_ + "_" + Foam::name(time_.timeIndex()) + ".vtp");
}


Foam::fileName Foam::vtkParticleWriter::seriesName() const
{
    return dir_/(name_ + ".vtp.series");
}


void Foam::vtkParticleWriter::open(const UList<point>& positions)
{
    if (format_.valid())
    {
        FatalErrorInFunction
            << "file " << file_ << " is still open"
            << exit(FatalError);
    }

    nPoints_ = positions.size();
    file_ = fileNameNow();

    mkDir(dir_);
    os_.open(file_);
    if (!os_.good())
    {
        FatalErrorInFunction
            << "cannot open " << file_ << " for writing"
            << exit(FatalError);
    }

    format_ = opts_.newFormatter(os_);
    vtk::formatter& fmt = format_();

    fmt.xmlHeader()
        .xmlComment
        (
            "case='" + time_.globalCaseName()
          + "' cloud='" + name_
          + "' time='" + time_.timeName()
          + "' index='" + Foam::name(time_.timeIndex()) + "'"
        )
        .beginVTKFile<vtk::fileTag::POLY_DATA>();

    fmt.beginFieldData()
        .writeTimeValue(time_.value())
        .endFieldData();

    fmt.tag
    (
        vtk::fileTag::PIECE,
        vtk::fileAttr::NUMBER_OF_POINTS, nPoints_,
        vtk::fileAttr::NUMBER_OF_VERTS, nPoints_
    );

    // Points
    fmt.tag(vtk::fileTag::POINTS)
        .beginDataArray<float, 3>(vtk::dataArrayAttr::POINTS);
    fmt.writeSize(vtk::sizeofData<float, 3>(nPoints_));
    vtk::writeList(fmt, positions);
    fmt.flush();
    fmt.endDataArray();
    fmt.endTag(vtk::fileTag::POINTS);

    // One vertex per particle, so ParaView renders them without a filter
    fmt.tag(vtk::fileTag::VERTS);

    fmt.beginDataArray<label>(vtk::dataArrayAttr::CONNECTIVITY);
    fmt.writeSize(vtk::sizeofData<label>(nPoints_));
    vtk::writeIdentity(fmt, nPoints_);
    fmt.flush();
    fmt.endDataArray();

    fmt.beginDataArray<label>(vtk::dataArrayAttr::OFFSETS);
    fmt.writeSize(vtk::sizeofData<label>(nPoints_));
    vtk::writeIdentity(fmt, nPoints_, 1);
    fmt.flush();
    fmt.endDataArray();

    fmt.endTag(vtk::fileTag::VERTS);

    fmt.beginPointData();
}


void Foam::vtkParticleWriter::close()
{
    if (!format_.valid())
    {
        return;
    }

    vtk::formatter& fmt = format_();
    fmt.endPointData();
    fmt.endPiece();
    fmt.endTag(vtk::fileTag::POLY_DATA).endVTKFile();

    format_.clear();
    os_.close();

    // First write of this run: reload the series of an earlier run and
    // drop what a restart overwrites (entries at or after this write, of
    // a run that went on, or was killed, after the restart time) and
    // entries whose file is gone
    const scalar t = time_.value();
    if (series_.empty())
    {
        series_.load(seriesName(), true, t);
    }
    series_.append(t, file_.name());

    // Under a temporary name, then renamed: a run killed here leaves the
    // series of the previous write intact
    const fileName tmp(seriesName() + ".tmp");
    {
        OFstream os(tmp);
        series_.print(os);
    }
    if (!mv(tmp, seriesName()))
    {
        FatalErrorInFunction
            << "cannot rename " << tmp << " to " << seriesName()
            << exit(FatalError);
    }
}


// ************************************************************************* //
