"""ASCII STL surfaces.

    writeStl(path, solids)    solids: [(name, triangles)], triangles an
                              (N, 3, 3) array or a list of 3 points each
    quadTriangles(quads)      (a, b, c), (a, c, d) of each quad (a, b, c, d)
    box(lo, hi)               the 12 triangles of an axis-aligned box
                              (openTop: without the face z = hi; inward:
                              normals into the box)
    plateX(x, y0, y1, z0, z1) a rectangle at x = const (normal +x)

The normals written are those of the vertex order (right hand); OpenFOAM
takes the orientation from the vertex order too.

Command line (tests):  python3 -m dempsph.stl box file.stl xmin ymin zmin
    xmax ymax zmax [name] [-openTop] [-inward]
"""
import os
import sys

import numpy as np


def quadTriangles(quads):
    tris = []
    for a, b, c, d in quads:
        tris.append((a, b, c))
        tris.append((a, c, d))
    return tris


def normals(tris):
    """Unit normals and twice the areas of triangles (N, 3, 3)"""
    tris = np.asarray(tris, dtype=float)
    n = np.cross(tris[:, 1] - tris[:, 0], tris[:, 2] - tris[:, 0])
    mag = np.linalg.norm(n, axis=1)
    return n/np.where(mag > 0, mag, 1)[:, None], mag


def writeStl(path, solids, precision=9):
    """ASCII STL, one 'solid' per (name, triangles); vertices with the
    given number of significant digits (OpenFOAM reads them as floats)"""
    d = os.path.dirname(path)
    if d:
        os.makedirs(d, exist_ok=True)
    vfmt = "      vertex %%.%dg %%.%dg %%.%dg\n" % ((precision,)*3)
    with open(path, "w") as f:
        for name, tris in solids:
            tris = np.asarray(tris, dtype=float).reshape(-1, 3, 3)
            n, _ = normals(tris) if len(tris) else (np.zeros((0, 3)), None)
            f.write("solid %s\n" % name)
            for t, nn in zip(tris, n):
                f.write("  facet normal %.9g %.9g %.9g\n" % tuple(nn))
                f.write("    outer loop\n")
                for v in t:
                    f.write(vfmt % tuple(v))
                f.write("    endloop\n  endfacet\n")
            f.write("endsolid %s\n" % name)


def box(lo, hi, openTop=False, inward=False):
    """Triangles of the box [lo, hi] (z up): bottom, y = lo, y = hi,
    x = lo, x = hi, top; outward normals unless inward"""
    x0, y0, z0 = lo
    x1, y1, z1 = hi
    quads = [
        ((x0, y0, z0), (x0, y1, z0), (x1, y1, z0), (x1, y0, z0)),  # bottom
        ((x0, y0, z0), (x1, y0, z0), (x1, y0, z1), (x0, y0, z1)),  # y0
        ((x0, y1, z0), (x0, y1, z1), (x1, y1, z1), (x1, y1, z0)),  # y1
        ((x0, y0, z0), (x0, y0, z1), (x0, y1, z1), (x0, y1, z0)),  # x0
        ((x1, y0, z0), (x1, y1, z0), (x1, y1, z1), (x1, y0, z1)),  # x1
    ]
    if not openTop:
        quads.append(
            ((x0, y0, z1), (x1, y0, z1), (x1, y1, z1), (x0, y1, z1)))
    if inward:
        quads = [(a, d, c, b) for a, b, c, d in quads]
    return quadTriangles(quads)


def plateX(x, y0, y1, z0, z1):
    """The rectangle x = const, y0..y1, z0..z1 (normal +x)"""
    return quadTriangles([((x, y0, z0), (x, y1, z0), (x, y1, z1),
                           (x, y0, z1))])


def main(argv):
    import argparse
    p = argparse.ArgumentParser(prog="python3 -m dempsph.stl",
                                description="Writes an axis-aligned box as"
                                " an ASCII STL", allow_abbrev=False)
    p.add_argument("shape", choices=["box"])
    p.add_argument("file")
    p.add_argument("bounds", nargs=6, type=float,
                   metavar="xmin ymin zmin xmax ymax zmax")
    p.add_argument("name", nargs="?", default="box")
    p.add_argument("-openTop", action="store_true", help="no face at zmax")
    p.add_argument("-inward", action="store_true", help="normals inward")
    a = p.parse_args(argv)
    writeStl(a.file, [(a.name, box(a.bounds[:3], a.bounds[3:], a.openTop,
                                   a.inward))])


if __name__ == "__main__":
    main(sys.argv[1:])
