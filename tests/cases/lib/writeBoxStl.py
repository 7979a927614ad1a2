#!/usr/bin/env python3
"""Write an axis-aligned box as an ASCII STL (12 triangles, normals inward).

Usage: writeBoxStl.py file.stl xmin ymin zmin xmax ymax zmax [name] [--open-top]
"""
import sys


def box_triangles(lo, hi, open_top=False):
    x0, y0, z0 = lo
    x1, y1, z1 = hi
    v = [(x0, y0, z0), (x1, y0, z0), (x1, y1, z0), (x0, y1, z0),
         (x0, y0, z1), (x1, y0, z1), (x1, y1, z1), (x0, y1, z1)]
    # quads ordered so the normal (right hand) points into the box
    quads = [(0, 1, 2, 3), (4, 7, 6, 5), (0, 4, 5, 1),
             (3, 2, 6, 7), (0, 3, 7, 4), (1, 5, 6, 2)]
    if open_top:
        quads = [q for q in quads if q != (4, 7, 6, 5)]
    tris = []
    for a, b, c, d in quads:
        tris.append((v[a], v[b], v[c]))
        tris.append((v[a], v[c], v[d]))
    return tris


def write_stl(path, tris, name="box"):
    def normal(t):
        (ax, ay, az), (bx, by, bz), (cx, cy, cz) = t
        ux, uy, uz = bx - ax, by - ay, bz - az
        vx, vy, vz = cx - ax, cy - ay, cz - az
        n = (uy * vz - uz * vy, uz * vx - ux * vz, ux * vy - uy * vx)
        m = sum(c * c for c in n) ** 0.5 or 1.0
        return tuple(c / m for c in n)
    with open(path, "w") as f:
        f.write("solid %s\n" % name)
        for t in tris:
            f.write("  facet normal %g %g %g\n    outer loop\n" % normal(t))
            for p in t:
                f.write("      vertex %.9g %.9g %.9g\n" % p)
            f.write("    endloop\n  endfacet\n")
        f.write("endsolid %s\n" % name)


if __name__ == "__main__":
    args = [a for a in sys.argv[1:] if not a.startswith("--")]
    lo = tuple(float(a) for a in args[1:4])
    hi = tuple(float(a) for a in args[4:7])
    name = args[7] if len(args) > 7 else "box"
    write_stl(args[0], box_triangles(lo, hi, "--open-top" in sys.argv), name)
