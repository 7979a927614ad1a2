#!/usr/bin/python3
# -----------------------------------------------------------------------------
#   dempsphFoam: drumSeparator tutorial
#
#   drumGeometry.py: parametric geometry of the laboratory float-sink drum.
#
#   Reads system/drumDict (radius, length, lifters, lifterHeight, lifterLip,
#   thickness, separatingWalls, omega, h, hdx, prefillVolume, ...; with the
#   files it #includes; an unknown keyword is an error that names the file
#   and lists the valid ones; any entry can be overridden on the command
#   line, e.g. "-lifters 8 -separatingWalls no") and writes
#
#     constant/triSurface/drum.stl            shell + lifters (rotating)
#     constant/triSurface/endWalls.stl        discharge and feed end plates
#     constant/triSurface/launder.stl         sink launder (fixed)
#     constant/triSurface/separatingWalls.stl vertical walls (fixed; only when
#                                             separatingWalls is on)
#     constant/triSurface/prefill.stl         closed volume of the prefill
#     constant/drumGeometry                   derived coordinates (zones, feed,
#                                             prefill, grain chunks), included
#                                             by the case dictionaries
#     constant/drumWalls                      the separating walls' entry of
#                                             constant/wallProperties
#
#   All STL files are ASCII.  Solids (lifters, launder, separating walls,
#   prefill) are closed and outward-oriented; the shell and the end plates
#   are sheets whose normals face the inside of the drum.  The script checks
#   closure, orientation and clearances and stops with a message if a
#   parameter set gives a machine that cannot work.
#
#   Coordinates: the drum axis is x (x = 0 discharge end on the left,
#   x = length feed end on the right), y is up (gravity -y), z across.
#   With omega > 0 (about +x) the bottom of the shell moves towards -z, so
#   the lifters rise on the -z side and pass the top towards +z.
#
#   Needs numpy and the project's python/dempsph package (matplotlib for
#   -plot).  drumGeometry.py -help lists the options.
# -----------------------------------------------------------------------------

import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.environ.get("DEMPSPH_PROJECT_DIR") or
                                os.path.join(os.path.dirname(
                                    os.path.abspath(__file__)), "..", ".."),
                                "python"))
from dempsph import cli, dictionary                         # noqa: E402
from dempsph.stl import normals, writeStl                   # noqa: E402


# -- Dictionary input ---------------------------------------------------------

DEFAULTS = {
    "radius": 0.2,
    "length": 0.4,
    "lifters": 4,
    "lifterHeight": 0.035,
    "lifterLip": 0.015,
    "thickness": 0.006,
    "separatingWalls": "yes",
    "nSegments": 128,
    "omega": 1.5707963,
    "h": 0.008,
    "hdx": 1.3,
    "prefillVolume": 0.0198,
    "solidFeedRate": 0.0293,
    "waterFeedRate": 2.07e-3,
    "feedStart": 1.0,
    "feedInterval": 0.09,
}


def parameters(argv):
    """The case folder, the file of the sketch and the parameters: the
    defaults, system/drumDict (with what it includes: unknown keywords are
    an error), the command line"""
    p = cli.argumentParser(
        "Parametric geometry of the drum separator from system/drumDict;"
        " an option -<keyword> <value> overrides the dictionary's entry.")
    cli.addCase(p)
    p.add_argument("-plot", metavar="file.png",
                   help="a sketch of the machine (needs matplotlib)")
    for k, v in DEFAULTS.items():
        p.add_argument("-" + k, metavar="value",
                       help="(default %s)" % v)
    args = p.parse_args(argv)
    par = dict(DEFAULTS)
    dictFile = os.path.join(args.case, "system", "drumDict")
    try:
        if os.path.isfile(dictFile):
            d = dictionary.readDict(dictFile)
            dictionary.checkKeywords(d, DEFAULTS)
            for k, v in d.items():
                if isinstance(v, dict):
                    raise dictionary.DictionaryError(
                        "%s: '%s' is a sub-dictionary; the entries of"
                        " drumDict are 'keyword value;'"
                        % (d.origin[k], k))
                par[k] = v
        for k in DEFAULTS:
            if getattr(args, k) is not None:
                par[k] = getattr(args, k)
        for k in par:
            if k == "separatingWalls":
                par[k] = dictionary.switch(par[k], k)
            elif k in ("lifters", "nSegments"):
                par[k] = int(float(par[k]))
            else:
                par[k] = float(par[k])
    except (dictionary.DictionaryError, ValueError) as e:
        cli.fail(str(e))
    return args, par


# -- Geometry primitives --------------------------------------------------------

def signedArea(poly):
    """Signed area of a 2D polygon (counter-clockwise > 0)."""
    u, v = poly[:, 0], poly[:, 1]
    return 0.5*np.sum(u*np.roll(v, -1) - np.roll(u, -1)*v)


def earClip(poly):
    """Triangulate a simple counter-clockwise polygon (indices)."""
    idx = list(range(len(poly)))
    tris = []

    def cross(o, a, b):
        return (a[0] - o[0])*(b[1] - o[1]) - (a[1] - o[1])*(b[0] - o[0])

    guard = 0
    while len(idx) > 3:
        n = len(idx)
        for k in range(n):
            i0, i1, i2 = idx[(k - 1) % n], idx[k], idx[(k + 1) % n]
            a, b, c = poly[i0], poly[i1], poly[i2]
            if cross(a, b, c) <= 1e-14:
                continue                    # reflex or degenerate corner
            # an ear must hold no other vertex, inside or on its new
            # diagonal c-a
            eps = 1e-12*max(1.0, abs(cross(a, b, c)))
            inside = False
            for j in idx:
                if j in (i0, i1, i2):
                    continue
                q = poly[j]
                d0, d1, d2 = cross(a, b, q), cross(b, c, q), cross(c, a, q)
                if d0 > eps and d1 > eps and d2 > eps:
                    inside = True
                elif abs(d2) <= eps and d0 > eps and d1 > eps:
                    inside = True
                elif abs(d2) <= eps and np.dot(q - a, c - a) > 0 \
                        and np.dot(q - c, a - c) > 0:
                    inside = True
                if inside:
                    break
            if not inside:
                tris.append((i0, i1, i2))
                del idx[k]
                break
        else:
            sys.exit("drumGeometry.py: polygon triangulation failed")
        guard += 1
        if guard > 100000:
            sys.exit("drumGeometry.py: polygon triangulation did not end")
    tris.append(tuple(idx))
    return tris


def to3d(x, yz):
    """Points (x, y, z) from a scalar x and 2D (y, z) coordinates."""
    yz = np.atleast_2d(yz)
    return np.column_stack([np.full(len(yz), x), yz[:, 0], yz[:, 1]])


def extrude(poly, x0, x1):
    """Closed prism from a 2D polygon in (y, z) between x0 and x1, with
    outward normals.  (y, z) counter-clockwise has its normal along +x."""
    poly = np.asarray(poly, dtype=float)
    if signedArea(poly) < 0:
        poly = poly[::-1]
    a = to3d(x0, poly)
    b = to3d(x1, poly)
    n = len(poly)
    tris = []
    for i in range(n):
        j = (i + 1) % n
        tris.append((a[i], a[j], b[j]))
        tris.append((a[i], b[j], b[i]))
    for (i, j, k) in earClip(poly):
        tris.append((b[i], b[j], b[k]))     # +x cap
        tris.append((a[i], a[k], a[j]))     # -x cap
    return np.array(tris)


def rectangle(x, y0, y1, z0, z1, normalPlusX):
    """Two triangles of the rectangle x = const, normal +x or -x."""
    p = np.array([[x, y0, z0], [x, y1, z0], [x, y1, z1], [x, y0, z1]])
    t = [(p[0], p[1], p[2]), (p[0], p[2], p[3])]
    # (y, z) counter-clockwise gives +x
    if not normalPlusX:
        t = [(a, c, b) for (a, b, c) in t]
    return t


def plateWithWindow(x, half, window, normalPlusX):
    """Square sheet |y|,|z| <= half at x with a rectangular window
    (y0, y1, z0, z1) cut out: four rectangles around the window."""
    y0, y1, z0, z1 = window
    t = []
    t += rectangle(x, -half, y0, -half, half, normalPlusX)
    t += rectangle(x, y1, half, -half, half, normalPlusX)
    t += rectangle(x, y0, y1, -half, z0, normalPlusX)
    t += rectangle(x, y0, y1, z1, half, normalPlusX)
    return np.array(t)


def shell(radius, length, nSeg):
    """Open cylindrical sheet about x, normals towards the axis."""
    th = np.linspace(0, 2*np.pi, nSeg + 1)
    yz = radius*np.column_stack([np.cos(th), np.sin(th)])
    tris = []
    for k in range(nSeg):
        a0, a1 = to3d(0, yz[k])[0], to3d(0, yz[k + 1])[0]
        b0, b1 = to3d(length, yz[k])[0], to3d(length, yz[k + 1])[0]
        # outward would be (a0, a1, b1); reversed for inward
        tris.append((a0, b1, a1))
        tris.append((a0, b0, b1))
    return np.array(tris)


def box(lo, hi):
    """Closed axis-aligned box, outward normals."""
    (x0, y0, z0), (x1, y1, z1) = lo, hi
    return extrude([(y0, z0), (y1, z0), (y1, z1), (y0, z1)], x0, x1)


# -- Checks -------------------------------------------------------------------

def checkClosed(name, tris, tol=1e-9):
    """Every directed edge must be matched by its reverse exactly once, and
    the enclosed volume must be positive (outward normals)."""
    pts = tris.reshape(-1, 3)
    keys = np.round(pts/tol).astype(np.int64)
    _, ids = np.unique(keys, axis=0, return_inverse=True)
    ids = ids.reshape(-1, 3)
    edges = {}
    for f in ids:
        for a, b in ((f[0], f[1]), (f[1], f[2]), (f[2], f[0])):
            edges[(a, b)] = edges.get((a, b), 0) + 1
    bad = [e for e, c in edges.items()
           if c != 1 or edges.get((e[1], e[0]), 0) != 1]
    vol = np.sum(np.einsum("ij,ij->i", tris[:, 0],
                           np.cross(tris[:, 1], tris[:, 2])))/6.0
    _, area = normals(tris)
    if bad:
        sys.exit("drumGeometry.py: %s is not closed (%d open or"
                 " non-manifold edges)" % (name, len(bad)))
    if vol <= 0:
        sys.exit("drumGeometry.py: %s has inward normals (volume %g)"
                 % (name, vol))
    if np.any(area <= 0):
        sys.exit("drumGeometry.py: %s has degenerate triangles" % name)
    return vol


def require(ok, message):
    if not ok:
        sys.exit("drumGeometry.py: " + message)


# -- Output -------------------------------------------------------------------

def vec(v):
    return "(%.6g %.6g %.6g)" % tuple(v)


# -- The drum -----------------------------------------------------------------

def lifterPolygon(p, alpha, sense):
    """Outline (y, z) of one L-shaped lifter at angular position alpha:
    a radial web of height lifterHeight and, at its tip, a lip of length
    lifterLip pointing in the direction of motion (a bucket that keeps
    the lifted grains until the lifter has passed the top)."""
    R, hL, t, lip = (p["radius"], p["lifterHeight"], p["thickness"],
                     p["lifterLip"])
    er = np.array([np.cos(alpha), np.sin(alpha)])                # outward
    et = sense*np.array([-np.sin(alpha), np.cos(alpha)])          # motion
    # (s = depth below the shell radius, w = offset along the motion)
    if lip > 0:
        sw = [(-t, -t/2), (-t, t/2), (hL - t, t/2), (hL - t, t/2 + lip),
              (hL, t/2 + lip), (hL, -t/2)]
    else:
        sw = [(-t, -t/2), (-t, t/2), (hL, t/2), (hL, -t/2)]
    return np.array([(R - s)*er + w*et for (s, w) in sw])


def build(p):
    R, L, t = p["radius"], p["length"], p["thickness"]
    hL, lip, N = p["lifterHeight"], p["lifterLip"], p["lifters"]
    dx = p["h"]/p["hdx"]
    sense = 1.0 if p["omega"] >= 0 else -1.0
    half = R + 0.1*R                        # half side of the end plates
    gap = 0.001                             # lifter ends to the end plates

    require(R > 0 and L > 0 and t > 0, "radius, length, thickness must be > 0")
    require(N >= 1, "lifters must be >= 1")
    require(0 < hL < 0.4*R, "lifterHeight must be in (0, 0.4 radius)")
    require(0 <= lip < 0.5*hL + 0.01, "lifterLip too long")
    require(t < 0.5*hL, "thickness must be < lifterHeight/2")

    g = {}                                  # derived geometry
    rTip = R - hL                           # innermost radius of a lifter

    # Discharge end (x = 0): the plate is closed below the weir rim, the
    # window above it lets water and floats overflow into the FRZ
    yRim = -0.25*R
    dischargeWindow = (yRim, 0.5*R, -0.75*R, 0.75*R)
    # Feed end (x = L): window for the feed chute, above the water and
    # below the launder
    feedWindow = (0.05*R, 0.27*R, -0.3*R, 0.3*R)

    # Sink launder: U channel along the axis, above the water, under the
    # path of the lifter tips, shifted towards the side where the lifters
    # pass the top (grains leave the lips just after the top)
    zl0, zl1 = sense*(-0.2*R), sense*0.65*R
    zl0, zl1 = min(zl0, zl1), max(zl0, zl1)
    yFloor, yTop = 0.3*R, 0.425*R
    xl0, xl1 = 0.0, L
    launderPoly = [(yFloor - t, zl0), (yFloor - t, zl1), (yTop, zl1),
                   (yTop, zl1 - t), (yFloor, zl1 - t), (yFloor, zl0 + t),
                   (yTop, zl0 + t), (yTop, zl0)]
    cornerR = max(np.hypot(yTop, zl0), np.hypot(yTop, zl1))
    require(cornerR < rTip - 0.005,
            "launder corner (r = %.4g) hits the lifter tips (r = %.4g):"
            " lower lifterHeight" % (cornerR, rTip))

    # Separating walls: two vertical plates parallel to the axis, from
    # above the water into it, leaving the bottom open for sinking grains
    zw = 0.6*R
    yWallBottom, yWallTop = -0.4*R, 0.2*R
    wallCornerR = np.hypot(zw + t/2, yWallBottom)
    require(wallCornerR < rTip - 0.005,
            "separating walls (r = %.4g) hit the lifter tips (r = %.4g)"
            % (wallCornerR, rTip))
    require(yWallTop < yFloor - t - 0.002,
            "separating walls hit the launder")

    # Remove zones
    SRZ = ((xl0, yFloor, zl0 + t), (xl1, yTop, zl1 - t))
    # Both boxes start 1 mm beyond their plate: water that runs down the
    # plate's outer face (3-4 mm off it at h = 8 mm) falls through a wider
    # gap to the bottom of the domain, uncounted by the zone
    FRZ = ((-R, -1.2*R, -1.2*R), (-0.001, 1.2*R, 1.2*R))
    # Beyond the feed end: what splashes out through the feed window (a
    # real loss of the machine, booked apart from leaks out of the domain)
    spill = ((L + 0.001, -1.2*R, -1.2*R), (L + R, 1.2*R, 1.2*R))
    domain = ((-R - 0.01, -half - 0.01, -half - 0.01),
              (L + 0.1*R, half + 0.01, half + 0.01))

    # Feed box: mixture chunks appear here, under the launder, above the
    # water, near the feed end
    feed = ((L - 0.65*R, 0.05*R, -0.3*R), (L - 0.03*R, 0.25*R, 0.3*R))
    require(feed[1][1] < yFloor - t - 0.002, "feed box hits the launder")
    feedCornerR = np.hypot(feed[1][1], feed[1][2])
    require(feedCornerR < rTip - 0.005, "feed box reaches the lifters")

    # Prefill: the column of water generated at t = 0, inside the circle
    # of the lifter tips (so no particle starts in a lifter), below the
    # level that gives prefillVolume, cut around the separating walls
    clear = max(0.5*dx, 0.003)
    # OpenFOAM reads STL points in single precision: every span of the
    # prefill's box is kept half a cell away from a whole number of
    # lattice cells, so that the lattice cannot lose or gain a row
    Ri = rTip - clear
    Ri = 0.5*dx*(np.floor(2*Ri/dx - 0.5) + 0.5)
    xp0, xp1 = 0.5*dx, L - 0.5*dx
    walls = p["separatingWalls"]

    def prefillPolygon(level):
        require(-Ri < level < Ri, "prefill level outside the drum")
        a0, a1 = np.pi - np.arcsin(level/Ri), 2*np.pi + np.arcsin(level/Ri)
        # with the extremes of the circle that lie on the arc
        arc = np.linspace(a0, a1, 97)
        arc = np.unique(np.concatenate(
            [arc, [a for a in (np.pi, 1.5*np.pi, 2*np.pi) if a0 < a < a1]]))
        pts = [(Ri*np.sin(a), Ri*np.cos(a)) for a in arc]
        zEdge = np.sqrt(Ri**2 - level**2)
        # top line from right to left, notched round the walls
        if walls and level > yWallBottom - clear:
            require(zw + t/2 + clear < zEdge - clear,
                    "prefill level too low for the separating walls")
            for zc in (zw, -zw):
                zo, zi = zc + np.sign(zc)*(t/2 + clear), \
                    zc - np.sign(zc)*(t/2 + clear)
                zA, zB = max(zo, zi), min(zo, zi)
                yb = yWallBottom - clear
                require(yb > -np.sqrt(max(Ri**2 - zA**2, 0)) + 1e-4,
                        "prefill cannot pass under the separating walls at"
                        " dx = %.4g m: use a smaller h" % dx)
                pts += [(level, zA), (yb, zA), (yb, zB), (level, zB)]
        return np.array(pts)

    def prefillArea(level):
        return abs(signedArea(prefillPolygon(level)))

    # Lattice of particleRegion::lattice: cells from the lower corner of
    # the bounding box of the surface as written, n = floor(span/dx + 1e-9)
    # per direction, centres tested for inside
    def rounded(v):
        return np.array([float("%.12g" % x) for x in np.ravel(v)]).reshape(
            np.shape(v))

    def latticeCells(x0, x1, poly):
        poly = rounded(poly)
        lo, hi = poly.min(axis=0), poly.max(axis=0)
        x0, x1 = rounded([x0, x1])
        nxl = int(np.floor((x1 - x0)/dx + 1e-9))
        ny = int(np.floor((hi[0] - lo[0])/dx + 1e-9))
        nz = int(np.floor((hi[1] - lo[1])/dx + 1e-9))
        cy = lo[0] + dx*(np.arange(ny) + 0.5)
        cz = lo[1] + dx*(np.arange(nz) + 0.5)
        Y, Z = np.meshgrid(cy, cz, indexing="ij")
        cells = np.column_stack([Y.ravel(), Z.ravel()])
        return nxl, int(pointInPolygon(cells, poly).sum())

    nx = int(np.floor((xp1 - xp0)/dx + 1e-9))

    def latticeCount(level, nxk=None):
        nxk = nx if nxk is None else nxk
        # the x extent holds nxk cells with a margin against round-off
        _, nyz = latticeCells(xp0, xp0 + (nxk + 0.5)*dx,
                              prefillPolygon(level))
        return nxk*nyz

    # Level whose lattice holds prefillVolume: bisection on the count,
    # then the closest of the two levels bracketing the target and of a
    # few shorter lengths (one lattice row in y is a large step)
    lo, hi = -Ri + 1e-6, min(Ri - 1e-6, yFloor - t - clear)
    nTarget = p["prefillVolume"]/dx**3
    if latticeCount(hi) < nTarget:
        lo = hi
    for _ in range(60):
        mid = 0.5*(lo + hi)
        if latticeCount(mid) < nTarget:
            lo = mid
        else:
            hi = mid
    best = None
    for lev in (lo, hi):
        nyz = latticeCount(lev, 1)
        for nxk in range(max(1, nx - 4), nx + 1):
            err = abs(nxk*nyz - nTarget)
            if best is None or err < best[0]:
                best = (err, lev, nxk)
    _, level, nx = best
    # The top face between two rows of the lattice (0.75 dx above the
    # top row), so that no centre lies on it and the span is no whole
    # number of cells
    yLo = prefillPolygon(level)[:, 0].min()
    k = int(np.floor((level - yLo)/dx - 0.5))
    if yLo + (k + 0.5)*dx > level:
        k -= 1
    level = yLo + (k + 1.25)*dx
    while level > yFloor - t - 0.002 and k > 0:
        k -= 1
        level = yLo + (k + 1.25)*dx
    xp1 = xp0 + (nx + 0.5)*dx
    prefillPoly = prefillPolygon(level)
    nLattice = latticeCount(level)
    if abs(nLattice - nTarget) > 0.03*nTarget:
        print("drumGeometry: warning: the prefill holds %.4g m3 at"
              " dx = %.4g m inside the lifter tips (asked %.4g m3)"
              % (nLattice*dx**3, dx, p["prefillVolume"]))

    # Water volume below the weir rim (what stays after settling, without
    # feed); the circle segment of the shell
    dRim = R + yRim
    segArea = R**2*np.arccos((R - dRim)/R) - (R - dRim)*np.sqrt(
        2*R*dRim - dRim**2)

    # -- Surfaces -------------------------------------------------------------
    drumSolids = [("shell", shell(R, L, p["nSegments"]))]
    alphas = [np.pi/N + 2*np.pi*k/N for k in range(N)]
    for k, a in enumerate(alphas):
        lp = lifterPolygon(p, a, sense)
        drumSolids.append(("lifter%d" % k, extrude(lp, gap, L - gap)))

    endSolids = [
        ("dischargeEnd", plateWithWindow(0.0, half, dischargeWindow, True)),
        ("feedEnd", plateWithWindow(L, half, feedWindow, False)),
    ]
    launder = [("launder", extrude(launderPoly, xl0, xl1))]
    sepWalls = [
        ("separatingWall%d" % i,
         box((0.0, yWallBottom, zc - t/2), (L, yWallTop, zc + t/2)))
        for i, zc in enumerate((-zw, zw))
    ]
    prefill = [("prefill", extrude(prefillPoly, xp0, xp1))]

    # -- Checks ---------------------------------------------------------------
    for name, tris in drumSolids[1:] + launder + sepWalls + prefill:
        checkClosed(name, tris)
    nSh, _ = normals(drumSolids[0][1])
    cen = drumSolids[0][1].mean(axis=1)
    radial = cen.copy()
    radial[:, 0] = 0
    require(np.all(np.einsum("ij,ij->i", nSh, radial) < 0),
            "shell normals do not face the axis")
    for (name, tris), sign in zip(endSolids, (1, -1)):
        n, _ = normals(tris)
        require(np.all(sign*n[:, 0] > 0.999), name + " normals not inward")

    g.update({
        "dx": dx,
        "omega": p["omega"],
        "weirLevel": yRim,
        "retainedVolume": segArea*L,
        "prefillLevel": level,
        "prefillLattice": nLattice,
        "prefillLatticeVolume": nLattice*dx**3,
        "SRZ": SRZ, "FRZ": FRZ, "spill": spill, "domain": domain,
        "feed": feed,
        "lifterTipRadius": rTip,
        "launder": ((xl0, yFloor - t, zl0), (xl1, yTop, zl1)),
        "separatingWallZ": zw,
        "separatingWallY": (yWallBottom, yWallTop),
        "dischargeWindow": dischargeWindow,
        "feedWindow": feedWindow,
        "lifterAngles": alphas,
        "outlines": {
            "lifters": [lifterPolygon(p, a, sense) for a in alphas],
            "launder": np.array(launderPoly),
            "walls": [np.array([(yWallBottom, zc - t/2),
                                (yWallBottom, zc + t/2),
                                (yWallTop, zc + t/2),
                                (yWallTop, zc - t/2)])
                      for zc in (-zw, zw)] if walls else [],
            "prefill": prefillPoly,
        },
    })
    surfaces = {
        "drum.stl": drumSolids,
        "endWalls.stl": endSolids,
        "launder.stl": launder,
        "prefill.stl": prefill,
    }
    if walls:
        surfaces["separatingWalls.stl"] = sepWalls
    return g, surfaces


def pointInPolygon(pts, poly):
    """Even-odd test of many 2D points."""
    x, y = pts[:, 0], pts[:, 1]
    inside = np.zeros(len(pts), dtype=bool)
    n = len(poly)
    for i in range(n):
        (x0, y0), (x1, y1) = poly[i], poly[(i + 1) % n]
        cond = (y0 > y) != (y1 > y)
        with np.errstate(divide="ignore", invalid="ignore"):
            xc = x0 + (y - y0)*(x1 - x0)/(y1 - y0)
        inside ^= cond & (x < xc)
    return inside


def writeGeometryDict(fileName, p, g, endTime):
    L = []
    w = L.append
    w(dictionary.HEADER)
    w("// Written by drumGeometry.py from system/drumDict: do not edit,"
      " regenerate.\n")
    w("// The case dictionaries #include it and use $:drum.<entry>.\n\n")
    w("drum\n{\n")
    i = "    "
    w(i + "radius          %.9g;\n" % p["radius"])
    w(i + "length          %.9g;\n" % p["length"])
    w(i + "origin          (0 0 0);\n")
    w(i + "axis            (1 0 0);\n")
    w(i + "omega           %.9g;   // rad/s\n" % p["omega"])
    w(i + "lifters         %d;\n" % p["lifters"])
    w(i + "separatingWalls %s;\n"
      % ("yes" if p["separatingWalls"] else "no"))
    w(i + "h               %.9g;\n" % p["h"])
    w(i + "dx              %.9g;\n" % g["dx"])
    w("\n" + i + "// Process\n")
    w(i + "solidFeedRate   %.9g;   // kg/s, PET + PP in equal volumes\n"
      % p["solidFeedRate"])
    w(i + "waterFeedRate   %.9g;   // m3/s\n" % p["waterFeedRate"])
    w(i + "feedStart       %.9g;   // s\n" % p["feedStart"])
    w(i + "feedInterval    %.9g;   // s\n" % p["feedInterval"])
    w(i + "solidChunkMass  %.9g;   // kg per chunk\n"
      % (p["solidFeedRate"]*p["feedInterval"]))
    w(i + "waterChunkVolume %.9g;  // m3 per chunk\n"
      % (p["waterFeedRate"]*p["feedInterval"]))
    w("\n" + i + "// Remove zones, domain box, feed box\n")
    for key in ("SRZ", "FRZ", "spill", "domain", "feed"):
        w(i + "%-15s %s;\n" % (key + "Min", vec(g[key][0])))
        w(i + "%-15s %s;\n" % (key + "Max", vec(g[key][1])))
    w("\n" + i + "// Prefill (constant/triSurface/prefill.stl)\n")
    w(i + "prefillVolume   %.9g;\n" % p["prefillVolume"])
    w(i + "prefillLevel    %.6g;\n" % g["prefillLevel"])
    w(i + "prefillLattice  %d;     // particles at spacing dx\n"
      % g["prefillLattice"])
    w("\n" + i + "// For information\n")
    w(i + "weirLevel       %.6g;   // lower rim of the discharge window\n"
      % g["weirLevel"])
    w(i + "retainedVolume  %.6g;   // m3 of water below the weir rim\n"
      % g["retainedVolume"])
    w(i + "lifterTipRadius %.6g;\n" % g["lifterTipRadius"])
    w("\n" + i + "// Grain chunks (time mass) from feedStart to endTime %g\n"
      % endTime)
    t0, dt = p["feedStart"], p["feedInterval"]
    m = p["solidFeedRate"]*dt
    nChunks = int(np.floor((endTime - t0)/dt + 1e-9)) + 1 if endTime >= t0 \
        else 0
    w(i + "grainChunks\n" + i + "(\n")
    for k in range(nChunks):
        w(i + "    (%.9g %.9g)\n" % (t0 + k*dt, m))
    w(i + ");\n")
    w("}\n")
    w("\n// ************************************************************"
      "************* //\n")
    open(fileName, "w").write("".join(L))


def writeWallsInclude(fileName, p):
    """The separating walls' entry of constant/wallProperties (empty
    without them), #included inside its 'walls' dictionary."""
    text = ("// Written by drumGeometry.py: the separating walls of"
            " constant/wallProperties\n")
    if p["separatingWalls"]:
        text += ("separatingWalls\n{\n"
                 "    file        \"separatingWalls.stl\";\n"
                 "    material    steel;\n}\n")
    else:
        text += "// (separatingWalls no: none)\n"
    open(fileName, "w").write(text)


def endTimeOf(caseDir):
    """endTime of system/controlDict (with what it includes), 40 without"""
    f = os.path.join(caseDir, "system", "controlDict")
    if os.path.isfile(f):
        e = dictionary.readDict(f)
        if "endTime" in e:
            return float(e["endTime"])
    return 40.0


def plot(fileName, p, g):
    """Cross-section (y, z) and side view (x, y) of the machine."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.patches import Polygon, Rectangle

    R, L = p["radius"], p["length"]
    o = g["outlines"]
    fig, (a, b) = plt.subplots(1, 2, figsize=(11, 5))

    def poly(ax, yz, **kw):
        ax.add_patch(Polygon(np.asarray(yz)[:, ::-1], closed=True, **kw))

    th = np.linspace(0, 2*np.pi, 200)
    a.plot(R*np.sin(th), R*np.cos(th), "k", lw=1.5)
    poly(a, o["prefill"], fc="#9ecae1", ec="#3182bd", alpha=0.5,
         label="prefill")
    for lp in o["lifters"]:
        poly(a, lp, fc="0.3", ec="k")
    poly(a, o["launder"], fc="#fdae6b", ec="#e6550d", label="launder")
    for k, wp in enumerate(o["walls"]):
        poly(a, wp, fc="#74c476", ec="#31a354",
             label="separating walls" if k == 0 else None)
    for key, col in (("SRZ", "#e6550d"), ("feed", "#756bb1")):
        lo, hi = g[key]
        a.add_patch(Rectangle((lo[2], lo[1]), hi[2] - lo[2], hi[1] - lo[1],
                              fill=False, ec=col, ls="--", lw=1.5,
                              label=key))
    a.axhline(g["weirLevel"], color="#3182bd", ls=":", lw=1,
              label="weir rim")
    a.annotate("", xy=(-0.6*R, -0.85*R), xytext=(0.3*R, -0.95*R),
               arrowprops=dict(arrowstyle="->", color="k"))
    a.text(-0.15*R, -0.8*R, "rotation", ha="center", fontsize=8)
    a.set_aspect("equal")
    a.set_xlim(-1.15*R, 1.15*R)
    a.set_ylim(-1.15*R, 1.15*R)
    a.set_xlabel("z (m)")
    a.set_ylabel("y (m)")
    a.set_title("cross-section, seen from the discharge end (x = 0)")
    a.legend(fontsize=7, loc="lower right")

    b.plot([0, L], [R, R], "k", [0, L], [-R, -R], "k", lw=1.5)
    for x, win in ((0.0, g["dischargeWindow"]), (L, g["feedWindow"])):
        y0, y1 = win[0], win[1]
        b.plot([x, x], [-1.1*R, y0], "k", [x, x], [y1, 1.1*R], "k", lw=3)
    lo, hi = g["launder"]
    b.add_patch(Rectangle((lo[0], lo[1]), hi[0] - lo[0], hi[1] - lo[1],
                          fc="#fdae6b", ec="#e6550d"))
    for key, col in (("SRZ", "#e6550d"), ("FRZ", "#3182bd"),
                     ("feed", "#756bb1")):
        lo, hi = g[key]
        b.add_patch(Rectangle((lo[0], lo[1]), hi[0] - lo[0], hi[1] - lo[1],
                              fill=False, ec=col, ls="--", lw=1.5))
        b.text(0.5*(lo[0] + hi[0]), hi[1] + 0.01, key, color=col,
               ha="center", fontsize=8)
    b.axhline(g["weirLevel"], color="#3182bd", ls=":", lw=1)
    b.set_aspect("equal")
    b.set_xlim(-1.05*R, L + 0.2*R)
    b.set_ylim(-1.3*R, 1.3*R)
    b.set_xlabel("x (m)")
    b.set_title("side view: discharge end (left), feed end (right)")
    fig.tight_layout()
    fig.savefig(fileName, dpi=110)


def main(argv):
    args, p = parameters(argv)
    caseDir, plotFile = args.case, args.plot
    g, surfaces = build(p)
    triDir = os.path.join(caseDir, "constant", "triSurface")
    os.makedirs(triDir, exist_ok=True)
    old = os.path.join(triDir, "separatingWalls.stl")
    if os.path.exists(old) and "separatingWalls.stl" not in surfaces:
        os.remove(old)
    nTri = 0
    for fileName, solids in surfaces.items():
        writeStl(os.path.join(triDir, fileName), solids, precision=12)
        nTri += sum(len(t) for _, t in solids)
    writeGeometryDict(os.path.join(caseDir, "constant", "drumGeometry"), p, g,
                      endTimeOf(caseDir))
    writeWallsInclude(os.path.join(caseDir, "constant", "drumWalls"), p)

    print("drumGeometry: R %.4g m, L %.4g m, %d lifters (height %.4g m,"
          " lip %.4g m), separating walls %s"
          % (p["radius"], p["length"], p["lifters"], p["lifterHeight"],
             p["lifterLip"], "yes" if p["separatingWalls"] else "no"))
    print("    %d triangles in %s" % (nTri, ", ".join(sorted(surfaces))))
    print("    prefill %.5g m3 up to y = %.4g m: %d particles at dx = %.4g m"
          " (%.5g m3)" % (p["prefillVolume"], g["prefillLevel"],
                          g["prefillLattice"], g["dx"],
                          g["prefillLatticeVolume"]))
    print("    weir rim y = %.4g m (%.5g m3 below it), lifter tips at"
          " r = %.4g m" % (g["weirLevel"], g["retainedVolume"],
                           g["lifterTipRadius"]))
    print("    closed solids checked, sheet normals face the drum")
    if plotFile:
        plot(plotFile, p, g)
        print("    sketch in " + plotFile)


if __name__ == "__main__":
    main(sys.argv[1:])
