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
    Unit tests of the STL walls (triSurfaceWall, wallList): closest points
    and normals on a unit cube, face/edge/vertex contacts counted once
    where triangles meet, a rotating and a translating wall (positions,
    velocity omega x r, sub-step placement), removeAt, VTK output and
    input errors naming the file and keyword.

\*---------------------------------------------------------------------------*/

#include <gtest/gtest.h>

#include "wallList.H"
#include "Time.H"
#include "particleRegion.H"
#include "OSspecific.H"
#include "OFstream.H"
#include "IFstream.H"
#include "IStringStream.H"
#include "Random.H"
#include "mathematicalConstants.H"

#include <string>
#include <sstream>

using namespace Foam;

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace
{

//- Write an ASCII STL of the axis-aligned box [lo, hi] (12 triangles,
//  outward normals)
void writeBoxSTL(const fileName& file, const point& lo, const point& hi)
{
    const point c[8] =
    {
        point(lo.x(), lo.y(), lo.z()), point(hi.x(), lo.y(), lo.z()),
        point(hi.x(), hi.y(), lo.z()), point(lo.x(), hi.y(), lo.z()),
        point(lo.x(), lo.y(), hi.z()), point(hi.x(), lo.y(), hi.z()),
        point(hi.x(), hi.y(), hi.z()), point(lo.x(), hi.y(), hi.z())
    };
    // Quads with outward orientation, each split into two triangles
    const int q[6][4] =
    {
        {0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4},
        {2, 3, 7, 6}, {1, 2, 6, 5}, {0, 4, 7, 3}
    };

    OFstream os(file);
    os  << "solid box\n";
    for (const auto& f : q)
    {
        const int tri[2][3] = {{f[0], f[1], f[2]}, {f[0], f[2], f[3]}};
        for (const auto& t : tri)
        {
            const vector n
            (
                normalised((c[t[1]] - c[t[0]]) ^ (c[t[2]] - c[t[0]]))
            );
            os  << "  facet normal " << n.x() << ' ' << n.y() << ' '
                << n.z() << "\n    outer loop\n";
            for (const int v : t)
            {
                os  << "      vertex " << c[v].x() << ' ' << c[v].y()
                    << ' ' << c[v].z() << '\n';
            }
            os  << "    endloop\n  endfacet\n";
        }
    }
    os  << "endsolid box\n";
}


//- Write an ASCII STL of the square [0, 1]^2 at z = 0, n x n quads, each
//  split along alternating diagonals (many shared edges and vertices)
void writePlaneSTL(const fileName& file, const label n)
{
    OFstream os(file);
    os  << "solid plane\n";
    auto tri = [&](const point& a, const point& b, const point& c)
    {
        os  << "  facet normal 0 0 1\n    outer loop\n";
        for (const point& v : {a, b, c})
        {
            os  << "      vertex " << v.x() << ' ' << v.y() << ' ' << v.z()
                << '\n';
        }
        os  << "    endloop\n  endfacet\n";
    };
    os.precision(17);
    const scalar h = 1.0/n;
    for (label i = 0; i < n; ++i)
    {
        for (label j = 0; j < n; ++j)
        {
            const point p00(i*h, j*h, 0), p10((i+1)*h, j*h, 0);
            const point p01(i*h, (j+1)*h, 0), p11((i+1)*h, (j+1)*h, 0);
            if ((i + j) % 2)
            {
                tri(p00, p10, p11);
                tri(p00, p11, p01);
            }
            else
            {
                tri(p00, p10, p01);
                tri(p10, p11, p01);
            }
        }
    }
    os  << "endsolid plane\n";
}


//- A case folder (controlDict, constant/triSurface/cube.stl and an
//  optional wallProperties) in a fresh temporary folder
fileName makeCase
(
    const std::string& wallProperties = "",
    const scalar deltaT = 0.01
)
{
    char tmpl[] = "/tmp/dempsphWallsXXXXXX";
    const fileName root(::mkdtemp(tmpl));
    const fileName dir(root/"case");
    mkDir(dir/"system");
    mkDir(dir/"constant"/"triSurface");
    {
        OFstream os(dir/"system"/"controlDict");
        os  << "FoamFile { version 2.0; format ascii; class dictionary;"
            << " object controlDict; }\n"
            << "application dempsphFoam; startFrom startTime; startTime 0;"
            << " stopAt endTime; endTime 10; deltaT " << deltaT << ";"
            << " writeControl timeStep; writeInterval 1; purgeWrite 0;"
            << " writeFormat ascii; writePrecision 8; timeFormat general;"
            << " timePrecision 6;\n";
    }
    writeBoxSTL(dir/"constant"/"triSurface"/"cube.stl", point::zero,
        point::one);
    if (!wallProperties.empty())
    {
        OFstream os(dir/"constant"/"wallProperties");
        os  << "FoamFile { version 2.0; format ascii; class dictionary;"
            << " object wallProperties; }\n" << wallProperties.c_str()
            << '\n';
    }
    return dir;
}


autoPtr<Time> makeTime(const fileName& dir)
{
    return autoPtr<Time>::New
    (
        Time::controlDictName, dir.path(), dir.name(), "system", "constant",
        false, false
    );
}


//- Exact distance from p to the unit cube (outside: > 0)
scalar distanceToUnitCube(const point& p)
{
    vector d(Zero);
    for (direction i = 0; i < 3; ++i)
    {
        d[i] = max(max(-p[i], p[i] - 1), scalar(0));
    }
    return mag(d);
}

//- Full-precision number for dictionaries
std::string num(const scalar x)
{
    std::ostringstream os;
    os.precision(17);
    os << x;
    return os.str();
}


//- For gtest messages
std::string str(const vector& v)
{
    return "(" + std::to_string(v.x()) + " " + std::to_string(v.y()) + " "
        + std::to_string(v.z()) + ")";
}

const std::string cubeWall("walls { cube { file \"cube.stl\"; } }");

} // End anonymous namespace


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

TEST(walls, readsWallPropertiesAndBounds)
{
    const fileName dir(makeCase(cubeWall));
    autoPtr<Time> runTime(makeTime(dir));
    wallList walls(runTime());

    ASSERT_EQ(walls.size(), 1);
    EXPECT_EQ(walls[0].name(), word("cube"));
    EXPECT_EQ(walls[0].materialName(), word("wall"));
    EXPECT_TRUE(walls[0].active());
    EXPECT_FALSE(walls[0].moving());
    EXPECT_EQ(walls[0].surface().size(), 12);
    EXPECT_EQ(walls.findIndex("cube"), 0);
    EXPECT_EQ(walls.findIndex("none"), -1);
    EXPECT_NEAR(mag(walls.bounds().min() - point::zero), 0, 1e-12);
    EXPECT_NEAR(mag(walls.bounds().max() - point::one), 0, 1e-12);
}


TEST(walls, noWallPropertiesMeansNoWalls)
{
    const fileName dir(makeCase());
    autoPtr<Time> runTime(makeTime(dir));
    wallList walls(runTime());
    EXPECT_EQ(walls.size(), 0);

    DynamicList<wallContact> c;
    EXPECT_EQ(walls.findContacts(point(0.5, 0.5, 0.5), 1, c), 0);
}


TEST(walls, faceContactClosestPointAndNormal)
{
    const fileName dir(makeCase(cubeWall));
    autoPtr<Time> runTime(makeTime(dir));
    wallList walls(runTime());

    DynamicList<wallContact> c;

    // Outside, above the top face, away from the diagonal
    ASSERT_EQ(walls.findContacts(point(0.3, 0.6, 1.2), 0.3, c), 1);
    EXPECT_EQ(c[0].wall, 0);
    EXPECT_EQ(c[0].feature, label(wallContact::FACE));
    EXPECT_NEAR(mag(c[0].position - point(0.3, 0.6, 1)), 0, 1e-12);
    EXPECT_NEAR(mag(c[0].normal - vector(0, 0, 1)), 0, 1e-12);
    EXPECT_NEAR(c[0].distance, 0.2, 1e-12);
    EXPECT_NEAR(mag(c[0].velocity), 0, 1e-15);

    // Inside, near the bottom face: the normal points inwards (to p)
    c.clear();
    ASSERT_EQ(walls.findContacts(point(0.7, 0.4, 0.05), 0.1, c), 1);
    EXPECT_NEAR(mag(c[0].position - point(0.7, 0.4, 0)), 0, 1e-12);
    EXPECT_NEAR(mag(c[0].normal - vector(0, 0, 1)), 0, 1e-12);
    EXPECT_NEAR(c[0].distance, 0.05, 1e-12);

    // Out of reach
    c.clear();
    EXPECT_EQ(walls.findContacts(point(0.5, 0.5, 1.5), 0.3, c), 0);
    EXPECT_EQ(walls.findContacts(point(5, 5, 5), 0.3, c), 0);
}


TEST(walls, sharedDiagonalCountedOnce)
{
    const fileName dir(makeCase(cubeWall));
    autoPtr<Time> runTime(makeTime(dir));
    wallList walls(runTime());

    // Points exactly over the diagonals of the top face (both diagonals
    // tried: one of them is the shared triangle edge)
    for (const scalar s : {0.1, 0.25, 0.5, 0.75, 0.9})
    {
        for (const point& p : {point(s, s, 1.1), point(s, 1 - s, 1.1)})
        {
            DynamicList<wallContact> c;
            ASSERT_EQ(walls.findContacts(p, 0.2, c), 1) << str(p);
            EXPECT_NEAR(c[0].distance, 0.1, 1e-12);
            EXPECT_NEAR(mag(c[0].normal - vector(0, 0, 1)), 0, 1e-12);
        }
    }
}


TEST(walls, edgeAndVertexContactsCountedOnce)
{
    const fileName dir(makeCase(cubeWall));
    autoPtr<Time> runTime(makeTime(dir));
    wallList walls(runTime());

    // Over the cube edge y = 1, z = 1
    {
        DynamicList<wallContact> c;
        ASSERT_EQ(walls.findContacts(point(0.4, 1.1, 1.1), 0.2, c), 1);
        EXPECT_EQ(c[0].feature, label(wallContact::EDGE));
        EXPECT_NEAR(mag(c[0].position - point(0.4, 1, 1)), 0, 1e-12);
        EXPECT_NEAR(c[0].distance, 0.1*Foam::sqrt(2.0), 1e-12);
        EXPECT_NEAR
        (
            mag(c[0].normal - vector(0, 1, 1)/Foam::sqrt(2.0)), 0, 1e-12
        );
    }

    // Over the corner (1, 1, 1), shared by several triangles
    {
        DynamicList<wallContact> c;
        ASSERT_EQ(walls.findContacts(point(1.1, 1.1, 1.1), 0.2, c), 1);
        EXPECT_EQ(c[0].feature, label(wallContact::VERTEX));
        EXPECT_NEAR(mag(c[0].position - point::one), 0, 1e-12);
        EXPECT_NEAR(c[0].distance, 0.1*Foam::sqrt(3.0), 1e-12);
    }

    // Over the corner (0, 0, 0)
    {
        DynamicList<wallContact> c;
        ASSERT_EQ(walls.findContacts(point(-0.1, -0.05, -0.1), 0.2, c), 1);
        EXPECT_EQ(c[0].feature, label(wallContact::VERTEX));
        EXPECT_NEAR(mag(c[0].position), 0, 1e-12);
    }
}


TEST(walls, convexBodyGivesOneContactEverywhere)
{
    // A sphere outside a convex body touches it at one point: exactly one
    // contact, at the exact distance, wherever it is
    const fileName dir(makeCase(cubeWall));
    autoPtr<Time> runTime(makeTime(dir));
    wallList walls(runTime());

    Random rnd(1234);
    const scalar r = 0.15;
    label nTested = 0;
    DynamicList<wallContact> c;
    for (label i = 0; i < 20000; ++i)
    {
        const point p
        (
            -0.2 + 1.4*rnd.sample01<scalar>(),
            -0.2 + 1.4*rnd.sample01<scalar>(),
            -0.2 + 1.4*rnd.sample01<scalar>()
        );
        const scalar d = distanceToUnitCube(p);
        if (d <= 1e-9 || mag(d - r) < 1e-9)
        {
            continue;
        }
        c.clear();
        const label n = walls.findContacts(p, r, c);
        ASSERT_EQ(n, (d < r ? 1 : 0)) << str(p);
        if (n)
        {
            ++nTested;
            EXPECT_NEAR(c[0].distance, d, 1e-12);
            EXPECT_NEAR(mag(c[0].normal), 1, 1e-12);
            EXPECT_NEAR(mag(c[0].position + d*c[0].normal - p), 0, 1e-12);
        }
    }
    EXPECT_GT(nTested, 1000);
}


TEST(walls, finelyMeshedPlaneGivesOneContact)
{
    const fileName dir(makeCase("walls { floor { file \"plane.stl\"; } }"));
    writePlaneSTL(dir/"constant"/"triSurface"/"plane.stl", 10);
    autoPtr<Time> runTime(makeTime(dir));
    wallList walls(runTime());
    ASSERT_EQ(walls[0].surface().size(), 200);

    Random rnd(99);
    DynamicList<wallContact> c;
    const scalar r = 0.05;
    for (label i = 0; i < 20000; ++i)
    {
        // Over the interior, on grid lines and vertices too
        scalar x = 0.06 + 0.88*rnd.sample01<scalar>();
        scalar y = 0.06 + 0.88*rnd.sample01<scalar>();
        if (i % 4 == 1) { x = 0.1*label(10*x); }
        if (i % 4 == 2) { x = 0.1*label(10*x); y = 0.1*label(10*y); }
        if (i % 4 == 3) { y = x; }
        const scalar z = (i % 2 ? 1 : -1)*0.049*rnd.sample01<scalar>();
        const point p(x, y, z);
        c.clear();
        ASSERT_EQ(walls.findContacts(p, r, c), 1) << str(p);
        EXPECT_NEAR(c[0].distance, mag(z), 1e-12);
        EXPECT_NEAR(mag(c[0].position - point(x, y, 0)), 0, 1e-12);
    }
}


TEST(walls, insideCornerTouchesThreeFaces)
{
    const fileName dir(makeCase(cubeWall));
    autoPtr<Time> runTime(makeTime(dir));
    wallList walls(runTime());

    DynamicList<wallContact> c;
    ASSERT_EQ(walls.findContacts(point(0.1, 0.12, 0.14), 0.2, c), 3);
    for (const wallContact& w : c)
    {
        EXPECT_EQ(w.feature, label(wallContact::FACE));
    }
    // Along an inside edge: two faces
    c.clear();
    EXPECT_EQ(walls.findContacts(point(0.5, 0.1, 0.1), 0.15, c), 2);
}


TEST(walls, rotatingWallPositionAndVelocity)
{
    // 90 degrees about z through the origin after t = 1: the cube occupies
    // [-1, 0] x [0, 1] x [0, 1]
    const scalar omega = 0.5*constant::mathematical::pi;
    const fileName dir
    (
        makeCase
        (
            "walls { drum { file \"cube.stl\"; material steel;"
            " solidBodyMotionFunction rotatingMotion; origin (0 0 0);"
            " axis (0 0 1); omega " + num(omega) + "; } }",
            0.01
        )
    );
    autoPtr<Time> runTime(makeTime(dir));
    wallList walls(runTime());
    ASSERT_TRUE(walls[0].moving());
    EXPECT_EQ(walls[0].materialName(), word("steel"));

    for (label i = 0; i < 100; ++i)
    {
        ++runTime();
        walls.move();
    }
    EXPECT_NEAR(runTime().value(), 1, 1e-12);

    const vector Omega(0, 0, omega);
    EXPECT_NEAR(mag(walls[0].omega() - Omega), 0, 1e-9);
    EXPECT_NEAR(mag(walls.bounds().min() - point(-1, 0, 0)), 0, 1e-6);
    EXPECT_NEAR(mag(walls.bounds().max() - point(0, 1, 1)), 0, 1e-6);

    // Above the rotated top face
    DynamicList<wallContact> c;
    ASSERT_EQ(walls.findContacts(point(-0.3, 0.6, 1.2), 0.3, c), 1);
    EXPECT_NEAR(mag(c[0].position - point(-0.3, 0.6, 1)), 0, 1e-6);
    EXPECT_NEAR(mag(c[0].normal - vector(0, 0, 1)), 0, 1e-6);
    EXPECT_NEAR(c[0].distance, 0.2, 1e-6);
    EXPECT_NEAR(mag(c[0].velocity - (Omega ^ c[0].position)), 0, 1e-9);

    // Beside the rotated face x = -1 (was y = 1)
    c.clear();
    ASSERT_EQ(walls.findContacts(point(-1.1, 0.5, 0.5), 0.2, c), 1);
    EXPECT_NEAR(mag(c[0].normal - vector(-1, 0, 0)), 0, 1e-6);
    EXPECT_NEAR
    (
        mag(c[0].velocity - vector(-0.5*omega, -omega, 0)), 0, 1e-9
    );

    // Half a step back (sub-cycling): the wall is rotated by
    // -omega*deltaT/2 about z
    const scalar phi = -0.5*omega*0.01;
    const point q(-1, 0.5, 0.5);
    const point qBack(Foam::cos(phi)*q.x() - Foam::sin(phi)*q.y(),
        Foam::sin(phi)*q.x() + Foam::cos(phi)*q.y(), q.z());
    c.clear();
    ASSERT_EQ(walls.findContacts(qBack + vector(-0.1, 0, 0), 0.2, c, 0.5), 1);
    EXPECT_NEAR(c[0].distance, 0.1*Foam::cos(phi), 1e-9);
    EXPECT_NEAR(mag(c[0].normal - vector(-Foam::cos(phi), -Foam::sin(phi), 0)), 0, 1e-9);
}


TEST(walls, nearestDistanceIsTheExactDistanceWithinTheRadius)
{
    // Inside and outside the unit cube, and after the cube has turned by
    // 90 degrees about z (it then occupies [-1, 0] x [0, 1] x [0, 1])
    const scalar omega = 0.5*constant::mathematical::pi;
    const fileName dir
    (
        makeCase
        (
            "walls { drum { file \"cube.stl\";"
            " solidBodyMotionFunction rotatingMotion; origin (0 0 0);"
            " axis (0 0 1); omega " + num(omega) + "; } }",
            0.01
        )
    );
    autoPtr<Time> runTime(makeTime(dir));
    wallList walls(runTime());

    Random rnd(77);
    const scalar r = 0.3;
    label nNear = 0, nFar = 0;
    for (label step = 0; step <= 100; step += 100)
    {
        for (label i = 0; i < 5000; ++i)
        {
            const point q
            (
                -0.4 + 1.8*rnd.sample01<scalar>(),
                -0.4 + 1.8*rnd.sample01<scalar>(),
                -0.4 + 1.8*rnd.sample01<scalar>()
            );
            // Distance to the cube's surface, in and out
            scalar d = distanceToUnitCube(q);
            if (d == 0)
            {
                d = cmptMin(min(q, point::one - q));
            }
            // The world point of q after the turn
            const point p(step ? point(-q.y(), q.x(), q.z()) : q);
            const scalar dn = walls.nearestDistance(p, r);
            if (d < r)
            {
                ++nNear;
                EXPECT_NEAR(dn, d, 1e-9) << str(p);
            }
            else
            {
                ++nFar;
                EXPECT_EQ(dn, r) << str(p);
            }
        }
        for (label i = 0; i < 100; ++i)
        {
            ++runTime();
            walls.move();
        }
    }
    EXPECT_GT(nNear, 1000);
    EXPECT_GT(nFar, 1000);
}


//- The unit cube turning at 3 rad/s about an axis through (2, 1, 0)
const std::string offAxisRotatingCube
(
    "walls { w { file \"cube.stl\";"
    " solidBodyMotionFunction rotatingMotion; origin (2 1 0);"
    " axis (1 1 1); omega 3; } }"
);


TEST(walls, rotatingWallOffAxisVelocity)
{
    // Rotation about an axis through (2, 1, 0): U = omega ^ (x - origin)
    const fileName dir
    (
        makeCase(offAxisRotatingCube, 0.001)
    );
    autoPtr<Time> runTime(makeTime(dir));
    wallList walls(runTime());
    for (label i = 0; i < 37; ++i)
    {
        ++runTime();
        walls.move();
    }
    const vector Omega(3*vector(1, 1, 1)/Foam::sqrt(3.0));
    const point x(0.3, -0.7, 2.2);
    EXPECT_NEAR
    (
        mag(walls[0].velocity(x) - (Omega ^ (x - point(2, 1, 0)))), 0, 1e-9
    );
}


TEST(walls, subStepFramesMatchTheScrewOfTheStep)
{
    // prepareSubSteps tabulates the body frames of the fractions k/nSub:
    // the queries there must give what the screw of the step gives
    // (a wall of the same case that was not prepared), to round-off
    const fileName dir
    (
        makeCase(offAxisRotatingCube, 0.01)
    );
    autoPtr<Time> runTime(makeTime(dir));
    wallList prepared(runTime());
    wallList plain(runTime());
    const label nSub = 7;
    Random rnd(5);
    label nContacts = 0;
    for (label step = 0; step < 3; ++step)
    {
        ++runTime();
        prepared.move();
        plain.move();
        prepared[0].prepareSubSteps(nSub);

        for (label k = 1; k <= nSub; ++k)
        {
            const scalar fraction = scalar(k)/nSub;
            for (label i = 0; i < 200; ++i)
            {
                const point p
                (
                    -0.3 + 1.6*rnd.sample01<scalar>(),
                    -0.3 + 1.6*rnd.sample01<scalar>(),
                    -0.3 + 1.6*rnd.sample01<scalar>()
                );
                EXPECT_LT
                (
                    mag
                    (
                        prepared[0].bodyPoint(p, fraction)
                      - plain[0].bodyPoint(p, fraction)
                    ),
                    1e-13
                );

                DynamicList<wallContact> a, b;
                prepared.findContacts(p, 0.2, a, fraction);
                plain.findContacts(p, 0.2, b, fraction);
                ASSERT_EQ(a.size(), b.size()) << str(p) << " " << fraction;
                forAll(a, j)
                {
                    EXPECT_LT(mag(a[j].position - b[j].position), 1e-13);
                    // (p - q)/|p - q|: the points' round-off over the gap
                    EXPECT_LT
                    (
                        mag(a[j].normal - b[j].normal),
                        1e-13*(1 + 1/max(b[j].distance, 1e-6))
                    )   << "distance " << b[j].distance;
                    EXPECT_NEAR(a[j].distance, b[j].distance, 1e-13);
                    EXPECT_LT(mag(a[j].velocity - b[j].velocity), 1e-12);
                }
                nContacts += a.size();
            }
        }
    }
    EXPECT_GT(nContacts, 500);

    // A move clears the frames: the next step's queries are the screw's
    ++runTime();
    prepared.move();
    plain.move();
    const point p(0.5, 0.5, 1.1);
    EXPECT_EQ(prepared[0].bodyPoint(p, 3.0/7), plain[0].bodyPoint(p, 3.0/7));
}


TEST(walls, linearMotionVelocityAndPosition)
{
    const fileName dir
    (
        makeCase
        (
            "walls { w { file \"cube.stl\";"
            " solidBodyMotionFunction linearMotion; velocity (0.5 0 -1); } }",
            0.1
        )
    );
    autoPtr<Time> runTime(makeTime(dir));
    wallList walls(runTime());
    for (label i = 0; i < 10; ++i)
    {
        ++runTime();
        walls.move();
        walls.move();    // a second call in the same step does nothing
    }
    EXPECT_NEAR(mag(walls[0].velocity(point(3, 2, 1)) - vector(0.5, 0, -1)),
        0, 1e-12);
    DynamicList<wallContact> c;
    ASSERT_EQ(walls.findContacts(point(0.7, 0.5, -1.2 + 1e-3), 0.3, c), 1);
    EXPECT_NEAR(c[0].distance, 0.2 - 1e-3, 1e-12);
    EXPECT_NEAR(mag(c[0].velocity - vector(0.5, 0, -1)), 0, 1e-12);
}


TEST(walls, removeAtDeactivatesWall)
{
    const fileName dir
    (
        makeCase("walls { gate { file \"cube.stl\"; removeAt 0.05; } }", 0.01)
    );
    autoPtr<Time> runTime(makeTime(dir));
    wallList walls(runTime());
    DynamicList<wallContact> c;
    for (label i = 0; i < 4; ++i)
    {
        ++runTime();
        walls.move();
    }
    EXPECT_TRUE(walls[0].active());
    EXPECT_EQ(walls.findContacts(point(0.5, 0.5, 1.1), 0.2, c), 1);
    ++runTime();
    walls.move();
    EXPECT_FALSE(walls[0].active());
    c.clear();
    EXPECT_EQ(walls.findContacts(point(0.5, 0.5, 1.1), 0.2, c), 0);
}


TEST(walls, writeVTKSurfaceAndSeries)
{
    const fileName dir
    (
        makeCase
        (
            "walls { drum { file \"cube.stl\";"
            " solidBodyMotionFunction rotatingMotion; origin (0 0 0);"
            " axis (0 0 1); omega 1; } }"
        )
    );
    autoPtr<Time> runTime(makeTime(dir));
    wallList walls(runTime());
    for (label i = 0; i < 2; ++i)
    {
        ++runTime();
        walls.move();
        walls.writeVTK();
    }
    EXPECT_TRUE(isFile(dir/"VTK"/"drum_1.vtp"));
    EXPECT_TRUE(isFile(dir/"VTK"/"drum_2.vtp"));
    ASSERT_TRUE(isFile(dir/"VTK"/"drum.vtp.series"));

    IFstream is(dir/"VTK"/"drum.vtp.series");
    std::string all, line;
    while (is.getLine(line))
    {
        all += line;
    }
    EXPECT_NE(all.find("drum_1.vtp"), std::string::npos);
    EXPECT_NE(all.find("drum_2.vtp"), std::string::npos);

    IFstream vtp(dir/"VTK"/"drum_2.vtp");
    std::string head;
    while (vtp.getLine(line))
    {
        head += line;
    }
    EXPECT_NE(head.find("NumberOfPolys='12'"), std::string::npos);
}


TEST(walls, missingSTLFileIsNamed)
{
    const fileName dir
    (
        makeCase("walls { box { file \"missing.stl\"; } }")
    );
    autoPtr<Time> runTime(makeTime(dir));

    FatalIOError.throwExceptions();
    FatalError.throwExceptions();
    try
    {
        wallList walls(runTime());
        FAIL() << "no error for a missing STL file";
    }
    catch (const Foam::IOerror& err)
    {
        const std::string msg(err.message());
        EXPECT_NE(msg.find("missing.stl"), std::string::npos) << msg;
        EXPECT_NE(msg.find("'file'"), std::string::npos) << msg;
        EXPECT_NE(std::string(err.ioFileName()).find("wallProperties"),
            std::string::npos);
    }
    FatalIOError.dontThrowExceptions();
    FatalError.dontThrowExceptions();
}


TEST(walls, badEntriesAreReported)
{
    FatalIOError.throwExceptions();
    FatalError.throwExceptions();

    // Not a dictionary
    {
        const fileName dir(makeCase("walls { box 1; }"));
        autoPtr<Time> runTime(makeTime(dir));
        EXPECT_THROW(wallList walls(runTime()), Foam::IOerror);
    }
    // Missing 'file'
    {
        const fileName dir(makeCase("walls { box { material steel; } }"));
        autoPtr<Time> runTime(makeTime(dir));
        try
        {
            wallList walls(runTime());
            FAIL() << "no error for a missing 'file'";
        }
        catch (const Foam::IOerror& err)
        {
            EXPECT_NE(std::string(err.message()).find("file"),
                std::string::npos);
        }
    }
    // Bad scale
    {
        const fileName dir
        (
            makeCase("walls { box { file \"cube.stl\"; scale -1; } }")
        );
        autoPtr<Time> runTime(makeTime(dir));
        EXPECT_THROW(wallList walls(runTime()), Foam::IOerror);
    }
    // Unknown motion
    {
        const fileName dir
        (
            makeCase
            (
                "walls { box { file \"cube.stl\";"
                " solidBodyMotionFunction wobble; } }"
            )
        );
        autoPtr<Time> runTime(makeTime(dir));
        EXPECT_ANY_THROW(wallList walls(runTime()));
    }

    FatalIOError.dontThrowExceptions();
    FatalError.dontThrowExceptions();
}


//- Write an ASCII STL of the given triangles
void writeTrianglesSTL
(
    const fileName& file,
    const List<FixedList<point, 3>>& tris
)
{
    OFstream os(file);
    os  << "solid t\n";
    for (const auto& t : tris)
    {
        os  << "  facet normal 0 0 1\n    outer loop\n";
        for (const point& v : t)
        {
            os  << "      vertex " << v.x() << ' ' << v.y() << ' ' << v.z()
                << '\n';
        }
        os  << "    endloop\n  endfacet\n";
    }
    os  << "endsolid t\n";
}


//- The message of the FatalIOError constructing walls (empty if none)
std::string wallError(const fileName& dir)
{
    autoPtr<Time> runTime(makeTime(dir));
    FatalIOError.throwExceptions();
    FatalError.throwExceptions();
    std::string msg;
    try
    {
        wallList walls(runTime());
    }
    catch (const Foam::IOerror& err)
    {
        msg = std::string(err.message()) + " FILE "
            + std::string(err.ioFileName());
    }
    FatalIOError.dontThrowExceptions();
    FatalError.dontThrowExceptions();
    return msg;
}


TEST(walls, degenerateFacetsAreRefused)
{
    typedef FixedList<point, 3> tri;
    const tri good({point(0, 0, 0), point(1, 0, 0), point(0, 1, 0)});

    // Collinear vertices (facet 1)
    {
        const fileName dir(makeCase("walls { w { file \"bad.stl\"; } }"));
        writeTrianglesSTL
        (
            dir/"constant"/"triSurface"/"bad.stl",
            {good, tri({point(0, 0, 0), point(0.5, 0, 0), point(1, 0, 0)})}
        );
        const std::string msg(wallError(dir));
        EXPECT_NE(msg.find("bad.stl"), std::string::npos) << msg;
        EXPECT_NE(msg.find("facet 1 "), std::string::npos) << msg;
        EXPECT_NE(msg.find("collinear"), std::string::npos) << msg;
        EXPECT_NE(msg.find("wall 'w'"), std::string::npos) << msg;
        EXPECT_NE(msg.find("wallProperties"), std::string::npos) << msg;
    }
    // Two vertices the same point (facet 0), two such facets
    {
        const fileName dir(makeCase("walls { w { file \"bad.stl\"; } }"));
        const tri zero({point(0, 0, 0), point(0, 0, 0), point(1, 0, 0)});
        writeTrianglesSTL
        (
            dir/"constant"/"triSurface"/"bad.stl", {zero, good, zero}
        );
        const std::string msg(wallError(dir));
        EXPECT_NE(msg.find("facet 0 "), std::string::npos) << msg;
        EXPECT_NE(msg.find("zero area"), std::string::npos) << msg;
        EXPECT_NE(msg.find("2 degenerate"), std::string::npos) << msg;
    }
    // A thin but proper triangle and an open wall are accepted
    {
        const fileName dir(makeCase("walls { w { file \"ok.stl\"; } }"));
        writeTrianglesSTL
        (
            dir/"constant"/"triSurface"/"ok.stl",
            {good, tri({point(0, 0, 0), point(1, 1e-6, 0), point(1, 0, 0)})}
        );
        EXPECT_EQ(wallError(dir), "");
    }
}


TEST(regions, openSurfaceIsRefused)
{
    const fileName dir(makeCase());
    writeTrianglesSTL
    (
        dir/"constant"/"triSurface"/"open.stl",
        {FixedList<point, 3>({point(0, 0, 0), point(1, 0, 0), point(0, 1, 0)})}
    );
    autoPtr<Time> runTime(makeTime(dir));
    dictionary dict;
    dict.add("type", "triSurface");
    dict.add("file", "open.stl");

    FatalIOError.throwExceptions();
    FatalError.throwExceptions();
    std::string msg;
    try
    {
        autoPtr<particleRegion> r(particleRegion::New(dict, runTime()));
    }
    catch (const Foam::IOerror& err)
    {
        msg = err.message();
    }
    EXPECT_NE(msg.find("open.stl"), std::string::npos) << msg;
    EXPECT_NE(msg.find("3 open edge"), std::string::npos) << msg;
    EXPECT_NE(msg.find("not closed"), std::string::npos) << msg;

    // The closed cube is accepted, and its lattice estimated exactly
    dict.set("file", "cube.stl");
    autoPtr<particleRegion> cube(particleRegion::New(dict, runTime()));
    EXPECT_NEAR(cube->latticeEstimate(0.1), 1000, 1e-6);
    EXPECT_EQ(cube->lattice(0.1).size(), 1000);
    FatalIOError.dontThrowExceptions();
    FatalError.dontThrowExceptions();
}


// ************************************************************************* //
