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

// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<class Type>
void Foam::vtkParticleWriter::write
(
    const word& fieldName,
    const UList<Type>& field
)
{
    typedef typename pTraits<Type>::cmptType cmptType;
    const direction nCmpt(pTraits<Type>::nComponents);

    static_assert
    (
        std::is_same<label, cmptType>::value
     || std::is_floating_point<cmptType>::value,
        "label or floating-point vector space only"
    );

    if (!format_.valid())
    {
        FatalErrorInFunction
            << "no open file for field " << fieldName
            << exit(FatalError);
    }
    if (field.size() != nPoints_)
    {
        FatalErrorInFunction
            << "field " << fieldName << " has " << field.size()
            << " values for " << nPoints_ << " particles"
            << exit(FatalError);
    }

    vtk::formatter& fmt = format_();

    if (std::is_same<label, cmptType>::value)
    {
        fmt.beginDataArray<label, nCmpt>(fieldName);
        fmt.writeSize(vtk::sizeofData<label, nCmpt>(nPoints_));
    }
    else
    {
        fmt.beginDataArray<float, nCmpt>(fieldName);
        fmt.writeSize(vtk::sizeofData<float, nCmpt>(nPoints_));
    }
    vtk::writeList(fmt, field);
    fmt.flush();
    fmt.endDataArray();
}


// ************************************************************************* //
