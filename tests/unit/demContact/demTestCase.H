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

Description
    Helpers of the demContact unit tests: temporary case folders with a
    controlDict, STL walls written on the fly and the property files.

\*---------------------------------------------------------------------------*/

#ifndef demTestCase_H
#define demTestCase_H

#include "Time.H"
#include "OSspecific.H"
#include "OFstream.H"
#include "mathematicalConstants.H"
#include <string>
#include <sstream>

namespace demTest
{

using namespace Foam;

//- Full-precision number for dictionaries
inline std::string num(const scalar x)
{
    std::ostringstream os;
    os.precision(17);
    os << x;
    return os.str();
}


//- ASCII STL writer
class stlWriter
{
    OFstream os_;

public:

    explicit stlWriter(const fileName& file)
    :
        os_(file)
    {
        os_.precision(17);
        os_ << "solid wall\n";
    }

    ~stlWriter()
    {
        os_ << "endsolid wall\n";
    }

    void tri(const point& a, const point& b, const point& c)
    {
        const vector n(normalised((b - a) ^ (c - a)));
        os_ << "  facet normal " << n.x() << ' ' << n.y() << ' ' << n.z()
            << "\n    outer loop\n";
        for (const point& v : {a, b, c})
        {
            os_ << "      vertex " << v.x() << ' ' << v.y() << ' ' << v.z()
                << '\n';
        }
        os_ << "    endloop\n  endfacet\n";
    }

    void quad(const point& a, const point& b, const point& c, const point& d)
    {
        tri(a, b, c);
        tri(a, c, d);
    }
};


//- Square plane z = z0, |x|, |y| <= L/2, n x n quads
inline void writePlaneSTL
(
    const fileName& file,
    const scalar L,
    const label n = 4,
    const scalar z0 = 0
)
{
    stlWriter w(file);
    const scalar h = L/n;
    for (label i = 0; i < n; ++i)
    {
        for (label j = 0; j < n; ++j)
        {
            const scalar x0 = -0.5*L + i*h, y0 = -0.5*L + j*h;
            w.quad
            (
                point(x0, y0, z0), point(x0 + h, y0, z0),
                point(x0 + h, y0 + h, z0), point(x0, y0 + h, z0)
            );
        }
    }
}


//- Open box [lo, hi] without its top face (z = hi.z)
inline void writeOpenBoxSTL
(
    const fileName& file,
    const point& lo,
    const point& hi
)
{
    stlWriter w(file);
    const point c[8] =
    {
        point(lo.x(), lo.y(), lo.z()), point(hi.x(), lo.y(), lo.z()),
        point(hi.x(), hi.y(), lo.z()), point(lo.x(), hi.y(), lo.z()),
        point(lo.x(), lo.y(), hi.z()), point(hi.x(), lo.y(), hi.z()),
        point(hi.x(), hi.y(), hi.z()), point(lo.x(), hi.y(), hi.z())
    };
    w.quad(c[0], c[3], c[2], c[1]);     // bottom
    w.quad(c[0], c[1], c[5], c[4]);     // y = lo
    w.quad(c[2], c[3], c[7], c[6]);     // y = hi
    w.quad(c[1], c[2], c[6], c[5]);     // x = hi
    w.quad(c[0], c[4], c[7], c[3]);     // x = lo
}


//- Cylinder about the z axis, radius R, z in [z0, z1], n facets
inline void writeCylinderSTL
(
    const fileName& file,
    const scalar R,
    const scalar z0,
    const scalar z1,
    const label n
)
{
    stlWriter w(file);
    const scalar dphi = constant::mathematical::twoPi/n;
    for (label k = 0; k < n; ++k)
    {
        const scalar a = k*dphi, b = (k + 1)*dphi;
        const point p0(R*Foam::cos(a), R*Foam::sin(a), z0);
        const point p1(R*Foam::cos(b), R*Foam::sin(b), z0);
        w.quad(p0, p1, p1 + vector(0, 0, z1 - z0), p0 + vector(0, 0, z1 - z0));
    }
}


//- A case in a fresh temporary folder: system/controlDict and the given
//  constant files (name, content)
inline fileName makeCase
(
    const std::string& demProperties,
    const std::string& wallProperties = "",
    const std::string& g = "",
    const scalar deltaT = 1e-5,
    const scalar endTime = 10
)
{
    char tmpl[] = "/tmp/dempsphDemXXXXXX";
    const fileName root(::mkdtemp(tmpl));
    const fileName dir(root/"case");
    mkDir(dir/"system");
    mkDir(dir/"constant"/"triSurface");

    auto header = [](OFstream& os, const char* cls, const char* obj)
    {
        os  << "FoamFile { version 2.0; format ascii; class " << cls
            << "; object " << obj << "; }\n";
    };
    {
        OFstream os(dir/"system"/"controlDict");
        header(os, "dictionary", "controlDict");
        os  << "application dempsphFoam; startFrom startTime; startTime 0;"
            << " stopAt endTime; endTime " << num(endTime).c_str() << ";"
            << " deltaT " << num(deltaT).c_str() << ";"
            << " writeControl timeStep; writeInterval 1000000;"
            << " purgeWrite 0; writeFormat ascii; writePrecision 8;"
            << " timeFormat general; timePrecision 12;\n";
    }
    if (!demProperties.empty())
    {
        OFstream os(dir/"constant"/"demProperties");
        header(os, "dictionary", "demProperties");
        os  << demProperties.c_str() << '\n';
    }
    if (!wallProperties.empty())
    {
        OFstream os(dir/"constant"/"wallProperties");
        header(os, "dictionary", "wallProperties");
        os  << wallProperties.c_str() << '\n';
    }
    if (!g.empty())
    {
        OFstream os(dir/"constant"/"g");
        header(os, "uniformDimensionedVectorField", "g");
        os  << "dimensions [0 1 -2 0 0 0 0]; value " << g.c_str() << ";\n";
    }
    return dir;
}


inline autoPtr<Time> makeTime(const fileName& dir)
{
    return autoPtr<Time>::New
    (
        Time::controlDictName, dir.path(), dir.name(), "system", "constant",
        false, false
    );
}


//- Glass beads of the two-phase dam break, with a steel wall material
inline std::string materials
(
    const scalar e = 0.9,
    const scalar mu = 0.2,
    const scalar E = 1e8
)
{
    return
        "materials { glass { E " + num(E) + "; nu 0.2; e " + num(e)
      + "; mu " + num(mu) + "; rho 2500; }"
        " steel { E 2e11; nu 0.3; e " + num(e) + "; mu " + num(mu)
      + "; } }\n";
}

} // End namespace demTest

#endif

// ************************************************************************* //
