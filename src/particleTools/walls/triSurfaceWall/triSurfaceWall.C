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

#include "triSurfaceWall.H"
#include "triangleClosestPoint.H"
#include "surfaceChecks.H"
#include "Time.H"
#include "OSspecific.H"
#include "transformField.H"
#include "foamVtkSurfaceWriter.H"
#include <algorithm>

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace Foam
{

//- One closest-point record of a query (body frame)
struct triSurfaceWallHit
{
    label face;
    label feature;      // 0 face, 1 edge, 2 vertex
    label id;           // global edge or point label
    point position;
    scalar distSqr;
    bool keep;
};


//- Rodrigues rotation of v by angle phi about the unit axis a
static inline vector rotateAbout
(
    const vector& v,
    const vector& a,
    const scalar phi
)
{
    const scalar c = cos(phi);
    const scalar s = sin(phi);
    return c*v + s*(a ^ v) + ((1 - c)*(a & v))*a;
}

} // End namespace Foam


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::triSurfaceWall::readSurface(const dictionary& dict)
{
    fileName f(dict.get<fileName>("file"));
    f.expand();
    file_ = (f.isAbsolute() ? f : time_.constantPath()/"triSurface"/f);

    if (!isFile(file_))
    {
        FatalIOErrorInFunction(dict)
            << "wall '" << name_ << "': surface file " << file_
            << " (keyword 'file') not found" << nl
            << exit(FatalIOError);
    }

    const scalar scale = dict.lookupOrDefault<scalar>("scale", 1);
    if (!(scale > 0))
    {
        FatalIOErrorInFunction(dict)
            << "wall '" << name_ << "': entry 'scale' must be > 0, got "
            << scale << nl
            << exit(FatalIOError);
    }

    surf_ = triSurface(file_, scale);

    if (surf_.empty())
    {
        FatalIOErrorInFunction(dict)
            << "wall '" << name_ << "': surface file " << file_
            << " (keyword 'file') has no triangles" << nl
            << exit(FatalIOError);
    }

    // A facet without a normal: refused (surfaceChecks.H says why)
    surfaceChecks::checkFacets(surf_, file_, dict, "wall '" + name_ + "'");
}


void Foam::triSurfaceWall::calcAddressing()
{
    const List<labelledTri>& faces = surf_.localFaces();
    const edgeList& edges = surf_.edges();
    const labelListList& faceEdges = surf_.faceEdges();

    triEdges_.setSize(faces.size());

    forAll(faces, facei)
    {
        const labelledTri& f = faces[facei];
        for (label k = 0; k < 3; ++k)
        {
            const edge e(f[k], f[(k + 1) % 3]);
            triEdges_[facei][k] = -1;
            for (const label edgei : faceEdges[facei])
            {
                if (edges[edgei] == e)
                {
                    triEdges_[facei][k] = edgei;
                    break;
                }
            }
        }
    }

    faceNormals_ = surf_.faceNormals();

    // Demand-driven addressing used by the (threaded) queries: build it
    // now, once
    (void)surf_.edgeFaces();
    (void)surf_.pointFaces();
    (void)surf_.localPoints();
}


void Foam::triSurfaceWall::buildTree()
{
    treeBoundBox bb(surf_.localPoints());
    length_ = max(bb.mag(), VSMALL);

    // Slightly inflated so triangles on the bounding planes are inside,
    // as triSurfaceSearch does
    bb.inflate(1e-4);

    tree_.reset
    (
        new indexedOctree<treeDataTriSurface>
        (
            treeDataTriSurface
            (
                true, surf_, indexedOctree<treeDataTriSurface>::perturbTol()
            ),
            bb,
            10,     // maxLevel
            10,     // leaf size
            3.0     // duplicity
        )
    );
}


void Foam::triSurfaceWall::updateActive()
{
    active_ =
    (
        time_.value() < removeAt_ - 1e-6*mag(time_.deltaTValue())
    );
}


void Foam::triSurfaceWall::updateBounds()
{
    if (motionPtr_.valid())
    {
        bounds_ = boundBox(transformPoints(T_, surf_.localPoints())(), false);
    }
    else
    {
        bounds_ = boundBox(surf_.localPoints(), false);
    }
}


void Foam::triSurfaceWall::updateScrew(const scalar deltaT)
{
    // Relative motion x_n = Q x_{n-1} + s of the last step
    const quaternion Q(T_.r()*inv(T0_.r()));
    const vector s(T_.r().transform(T0_.t() - T_.t()));

    scalar w = Q.w();
    vector v = Q.v();
    if (w < 0)
    {
        w = -w;
        v = -v;
    }
    const scalar magV = mag(v);

    if (magV > 1e-15)
    {
        screwAngle_ = 2*atan2(magV, w);
        screwAxis_ = v/magV;
    }
    else
    {
        screwAngle_ = 0;
        screwAxis_ = vector(0, 0, 1);
    }

    screwAxial_ = (s & screwAxis_);
    screwShift_ = s - screwAxial_*screwAxis_;

    if (deltaT > 0)
    {
        const scalar theta = screwAngle_;
        const vector& a = screwAxis_;

        // f = (theta/2) cot(theta/2), with its series near 0
        const scalar f =
        (
            theta > 1e-4
          ? 0.5*theta/tan(0.5*theta)
          : 1 - sqr(theta)/12
        );

        omega_ = (theta/deltaT)*a;
        U0_ =
        (
            f*screwShift_
          - (0.5*theta)*(a ^ screwShift_)
          + screwAxial_*a
        )/deltaT;
    }
    else
    {
        omega_ = Zero;
        U0_ = Zero;
    }
}


Foam::point Foam::triSurfaceWall::screwMove
(
    const point& x,
    const scalar mu
) const
{
    const scalar theta = screwAngle_;
    const vector& a = screwAxis_;

    if (theta < 1e-12)
    {
        return x + mu*(screwShift_ + screwAxial_*a);
    }

    // Rotation by phi about the axis through c, with (I - R_phi) c written
    // through the shift normal to the axis (c never formed: it is far
    // away for small angles)
    const scalar phi = mu*theta;
    const scalar k = 1/tan(0.5*theta);
    const scalar c1 = 0.5*((1 - cos(phi)) + sin(phi)*k);
    const scalar c2 = 0.5*((1 - cos(phi))*k - sin(phi));

    return
        rotateAbout(x, a, phi)
      + c1*screwShift_ + c2*(a ^ screwShift_)
      + (mu*screwAxial_)*a;
}


Foam::vector Foam::triSurfaceWall::screwRotate
(
    const vector& v,
    const scalar mu
) const
{
    if (screwAngle_ < 1e-12)
    {
        return v;
    }
    return rotateAbout(v, screwAxis_, mu*screwAngle_);
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::triSurfaceWall::triSurfaceWall
(
    const word& name,
    const dictionary& dict,
    const Time& runTime
)
:
    name_(name),
    time_(runTime),
    material_(dict.lookupOrDefault<word>("material", "wall")),
    file_(),
    surf_(),
    motionPtr_(),
    removeAt_(dict.lookupOrDefault<scalar>("removeAt", VGREAT)),
    active_(true),
    movedTimeIndex_(runTime.timeIndex()),
    T_(septernion::I),
    T0_(septernion::I),
    screwAngle_(0),
    screwAxis_(0, 0, 1),
    screwShift_(Zero),
    screwAxial_(0),
    omega_(Zero),
    U0_(Zero),
    bounds_(),
    nSubFrames_(0),
    subFrameA_(),
    subFrameB_(),
    triEdges_(),
    faceNormals_(),
    tree_(),
    length_(1),
    series_()
{
    readSurface(dict);
    calcAddressing();
    buildTree();

    if (dict.found("solidBodyMotionFunction"))
    {
        motionPtr_ = solidBodyMotionFunction::New(dict, runTime);
        T_ = motionPtr_->transformation();
        T0_ = T_;
    }

    updateActive();
    updateBounds();

    // Restart: keep the series entries up to the start time
    series_.load
    (
        time_.globalPath()/"VTK"/(name_ + ".vtp"),
        true,
        time_.value() + 1e-6*mag(time_.deltaTValue())
    );
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::triSurfaceWall::move()
{
    if (time_.timeIndex() == movedTimeIndex_)
    {
        return;
    }
    movedTimeIndex_ = time_.timeIndex();

    updateActive();

    if (motionPtr_.valid())
    {
        T0_ = T_;
        T_ = motionPtr_->transformation();
        updateScrew(time_.deltaTValue());
        updateBounds();
    }
    nSubFrames_ = 0;
}


void Foam::triSurfaceWall::prepareSubSteps(const label nSub) const
{
    nSubFrames_ = 0;
    if (!motionPtr_.valid() || nSub < 2)
    {
        return;
    }
    if (subFrameA_.size() < nSub)
    {
        subFrameA_.setSize(nSub);
        subFrameB_.setSize(nSub);
    }

    // The map is affine: its columns from the images of the unit vectors
    for (label k = 1; k < nSub; ++k)
    {
        const scalar fraction = scalar(k)/nSub;
        const vector b(bodyPoint(Zero, fraction));
        const vector ax(bodyPoint(vector(1, 0, 0), fraction) - b);
        const vector ay(bodyPoint(vector(0, 1, 0), fraction) - b);
        const vector az(bodyPoint(vector(0, 0, 1), fraction) - b);
        subFrameA_[k] = tensor
        (
            ax.x(), ay.x(), az.x(),
            ax.y(), ay.y(), az.y(),
            ax.z(), ay.z(), az.z()
        );
        subFrameB_[k] = b;
    }
    nSubFrames_ = nSub;
}


Foam::point Foam::triSurfaceWall::bodyPoint
(
    const point& p,
    const scalar fraction
) const
{
    if (!motionPtr_.valid())
    {
        return p;
    }
    const label k = subFrame(fraction);
    if (k >= 0)
    {
        return (subFrameA_[k] & p) + subFrameB_[k];
    }
    const scalar mu = 1 - fraction;
    return T_.invTransformPoint(mag(mu) > SMALL ? screwMove(p, mu) : p);
}


Foam::scalar Foam::triSurfaceWall::nearestDistance
(
    const point& p,
    const scalar radius
) const
{
    if (!active_ || !(radius > 0))
    {
        return radius;
    }

    // Distances are the same in the body frame
    const point pb(bodyPoint(p));
    const pointIndexHit h(tree_->findNearest(pb, sqr(radius)));
    return h.hit() ? min(mag(h.hitPoint() - pb), radius) : radius;
}


bool Foam::triSurfaceWall::findCrossing
(
    const point& start,
    const point& end,
    const label wallIndex,
    wallContact& hit
) const
{
    if (!active_)
    {
        return false;
    }

    const point sb(bodyPoint(start));
    const pointIndexHit h(tree_->findLine(sb, bodyPoint(end)));
    if (!h.hit())
    {
        return false;
    }

    // The face normal on the side the segment came from
    vector n(faceNormals_[h.index()]);
    if (((sb - h.hitPoint()) & n) < 0)
    {
        n = -n;
    }
    point q(h.hitPoint());
    if (motionPtr_.valid())
    {
        q = T_.transformPoint(q);
        n = T_.r().transform(n);
    }

    hit = wallContact
    {
        wallIndex, h.index(), q, n, mag(q - start), velocity(q),
        wallContact::FACE
    };
    return true;
}


void Foam::triSurfaceWall::candidateFaces
(
    const point& pb,
    const scalar radius,
    DynamicList<label>& faces
) const
{
    if (!active_ || !(radius > 0))
    {
        return;
    }
    faces.append(tree_->findSphere(pb, sqr(radius)));
}


Foam::label Foam::triSurfaceWall::findContacts
(
    const point& p,
    const scalar radius,
    const label wallIndex,
    DynamicList<wallContact>& out,
    const scalar fraction
) const
{
    if (!active_ || !(radius > 0))
    {
        return 0;
    }

    // Triangles whose bounding boxes meet the sphere, each once
    const point pb(bodyPoint(p, fraction));
    const labelList candidates(tree_->findSphere(pb, sqr(radius)));

    return findContacts(p, radius, wallIndex, candidates, out, fraction);
}


Foam::label Foam::triSurfaceWall::findContacts
(
    const point& p,
    const scalar radius,
    const label wallIndex,
    const labelUList& candidates,
    DynamicList<wallContact>& out,
    const scalar fraction
) const
{
    if (!active_ || !(radius > 0) || candidates.empty())
    {
        return 0;
    }

    const bool moving = motionPtr_.valid();
    const scalar mu = 1 - fraction;
    const bool subStep = moving && mag(mu) > SMALL;
    const label frame = subStep ? subFrame(fraction) : -1;

    // Query point in the body frame
    const point pb(bodyPoint(p, fraction));
    const label nCand = candidates.size();

    // Per-thread work space, reused between calls
    static thread_local DynamicList<triSurfaceWallHit> hits;
    hits.clear();

    // Closest points within the radius
    const pointField& pts = surf_.localPoints();
    const List<labelledTri>& faces = surf_.localFaces();
    const scalar rSqr = sqr(radius);

    for (label ci = 0; ci < nCand; ++ci)
    {
        const label facei = candidates[ci];
        const labelledTri& f = faces[facei];

        const triangleHit h =
            triangleClosestPoint(pb, pts[f[0]], pts[f[1]], pts[f[2]]);

        const scalar dSqr = magSqr(pb - h.position);
        if (dSqr < rSqr)
        {
            label id = -1;
            if (h.feature == wallContact::EDGE)
            {
                id = triEdges_[facei][h.index];
            }
            else if (h.feature == wallContact::VERTEX)
            {
                id = f[h.index];
            }
            hits.append
            (
                triSurfaceWallHit{facei, h.feature, id, h.position, dSqr, true}
            );
        }
    }

    // Keep each contact once where triangles meet.  A closest point on
    // an edge or vertex is a contact of its own only if it is also the
    // closest point of every triangle around that feature (otherwise a
    // neighbour's face or another edge is nearer and is the contact).
    // The tolerance covers round-off in the squared distances; the same
    // tolerance merges points reached twice.
    const labelListList& edgeFaces = surf_.edgeFaces();
    const labelListList& pointFaces = surf_.pointFaces();
    const scalar tol = 1e-12*radius*(radius + length_);
    const label outStart = out.size();

    // Squared distance of face facei among the hits (all triangles
    // around a touched feature are within reach, so all are there)
    auto faceDistSqr = [&](const label facei)
    {
        for (const triSurfaceWallHit& o : hits)
        {
            if (o.face == facei)
            {
                return o.distSqr;
            }
        }
        return VGREAT;
    };

    for (triSurfaceWallHit& h : hits)
    {
        if (h.feature == wallContact::FACE)
        {
            continue;
        }
        const labelList& around =
        (
            h.feature == wallContact::EDGE
          ? edgeFaces[h.id]
          : pointFaces[h.id]
        );
        for (const label facei : around)
        {
            if (facei != h.face && faceDistSqr(facei) < h.distSqr - tol)
            {
                h.keep = false;
                break;
            }
        }
    }

    // The same point reached from several triangles (or twice through
    // round-off at a boundary): keep the nearer, then the first
    forAll(hits, hi0)
    {
        triSurfaceWallHit& h = hits[hi0];
        for (label hj = 0; h.keep && hj < hits.size(); ++hj)
        {
            triSurfaceWallHit& o = hits[hj];
            if
            (
                hj == hi0 || !o.keep
             || !(
                    (o.feature == h.feature && o.id == h.id && h.id >= 0)
                 || magSqr(o.position - h.position) < tol
                 )
            )
            {
                continue;
            }
            if (o.distSqr < h.distSqr || (o.distSqr == h.distSqr && hj < hi0))
            {
                h.keep = false;
            }
            else
            {
                o.keep = false;
            }
        }
    }

    for (const triSurfaceWallHit& h : hits)
    {
        if (!h.keep)
        {
            continue;
        }

        // Back to the world frame (a tabulated frame is a rotation:
        // its inverse is its transpose)
        point q(h.position);
        if (frame >= 0)
        {
            q = (q - subFrameB_[frame]) & subFrameA_[frame];
        }
        else if (moving)
        {
            q = T_.transformPoint(q);
            if (subStep)
            {
                q = screwMove(q, -mu);
            }
        }

        const scalar dist = sqrt(h.distSqr);
        vector n;
        if (dist > ROOTVSMALL)
        {
            n = (p - q)/mag(p - q);
        }
        else
        {
            // Centre on the surface: fall back to the face normal
            n = faceNormals_[h.face];
            if (frame >= 0)
            {
                n = n & subFrameA_[frame];
            }
            else if (moving)
            {
                n = T_.r().transform(n);
                if (subStep)
                {
                    n = screwRotate(n, -mu);
                }
            }
        }

        out.append
        (
            wallContact{wallIndex, h.face, q, n, dist, velocity(q), h.feature}
        );
    }

    return out.size() - outStart;
}


void Foam::triSurfaceWall::writeVTK()
{
    if (!Pstream::master())
    {
        return;
    }

    const fileName vtkDir(time_.globalPath()/"VTK");
    mkDir(vtkDir);

    const word base(name_ + "_" + Foam::name(time_.timeIndex()));

    pointField pts;
    faceList faces;
    if (active_)
    {
        pts =
        (
            motionPtr_.valid()
          ? transformPoints(T_, surf_.localPoints())()
          : surf_.localPoints()
        );
        const List<labelledTri>& tris = surf_.localFaces();
        faces.setSize(tris.size());
        forAll(tris, facei)
        {
            faces[facei] = face(tris[facei]);
        }
    }

    vectorField U(pts.size());
    forAll(pts, pointi)
    {
        U[pointi] = velocity(pts[pointi]);
    }

    vtk::surfaceWriter writer
    (
        pts,
        faces,
        vtk::formatType::INLINE_BASE64,
        vtkDir/base,
        false
    );
    writer.setTime(instant(time_.value(), time_.timeName()));
    writer.writeGeometry();
    writer.beginPointData(1);
    writer.write("U", U);
    writer.close();

    // First write of this run: keep the files of an earlier run (restart)
    // up to the current time
    const fileName seriesFile(vtkDir/(name_ + ".vtp.series"));
    if (series_.empty())
    {
        series_.load(seriesFile, true, time_.value());
    }
    series_.append(time_.value(), base + ".vtp");
    series_.write(seriesFile);
}


// ************************************************************************* //
