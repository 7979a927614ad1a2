"""Small helpers of the coupling case tests (no run script here: this folder
is not a test): STL boxes and plates, OpenFOAM dictionary headers, reading
ascii IOFields of time folders.  Python 3 + numpy."""
import os
import re
import numpy as np

HEADER = """/*--------------------------------*- C++ -*----------------------------------*\\
| =========                 |                                                 |
| \\\\      /  F ield         | dempsphFoam: DEM-SPH particle solver            |
|  \\\\    /   O peration     | built on OpenFOAM v1912                         |
|   \\\\  /    A nd           |                                                 |
|    \\\\/     M anipulation  |                                                 |
\\*---------------------------------------------------------------------------*/
FoamFile
{
    version     2.0;
    format      ascii;
    class       %s;
    location    "%s";
    object      %s;
}
// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

"""


def write_dict(path, body, cls="dictionary"):
    """Write an OpenFOAM dictionary file with the usual header"""
    os.makedirs(os.path.dirname(path), exist_ok=True)
    loc = os.path.basename(os.path.dirname(path))
    with open(path, "w") as f:
        f.write(HEADER % (cls, loc, os.path.basename(path)))
        f.write(body)
        f.write("\n// ****************************************************"
                "********************* //\n")


def _facets(quads):
    tris = []
    for q in quads:
        a, b, c, d = q
        tris.append((a, b, c))
        tris.append((a, c, d))
    return tris


def write_stl(path, name, tris):
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "w") as f:
        f.write("solid %s\n" % name)
        for t in tris:
            f.write("  facet normal 0 0 0\n    outer loop\n")
            for v in t:
                f.write("      vertex %.9g %.9g %.9g\n" % tuple(v))
            f.write("    endloop\n  endfacet\n")
        f.write("endsolid %s\n" % name)


def box_stl(path, name, lo, hi, open_top=False):
    """Box [lo, hi] (z up), optionally without its top face"""
    x0, y0, z0 = lo
    x1, y1, z1 = hi
    P = lambda x, y, z: (x, y, z)
    quads = [
        (P(x0, y0, z0), P(x0, y1, z0), P(x1, y1, z0), P(x1, y0, z0)),  # bottom
        (P(x0, y0, z0), P(x1, y0, z0), P(x1, y0, z1), P(x0, y0, z1)),  # y0
        (P(x0, y1, z0), P(x0, y1, z1), P(x1, y1, z1), P(x1, y1, z0)),  # y1
        (P(x0, y0, z0), P(x0, y0, z1), P(x0, y1, z1), P(x0, y1, z0)),  # x0
        (P(x1, y0, z0), P(x1, y1, z0), P(x1, y1, z1), P(x1, y0, z1)),  # x1
    ]
    if not open_top:
        quads.append(
            (P(x0, y0, z1), P(x1, y0, z1), P(x1, y1, z1), P(x0, y1, z1)))
    write_stl(path, name, _facets(quads))


def plate_x_stl(path, name, x, y0, y1, z0, z1):
    """Plane rectangle at x = const (a gate)"""
    quads = [((x, y0, z0), (x, y1, z0), (x, y1, z1), (x, y0, z1))]
    write_stl(path, name, _facets(quads))


# Reading --------------------------------------------------------------------

_num = r"[-+0-9.eE]+"


def read_field(path):
    """numpy array of an ascii IOField: (N,) scalars/labels or (N, 3)"""
    with open(path) as f:
        txt = f.read()
    # strip comments and the FoamFile header
    txt = re.sub(r"//.*", "", txt)
    txt = re.sub(r"/\*.*?\*/", "", txt, flags=re.S)
    txt = re.sub(r"FoamFile\s*\{.*?\}", "", txt, flags=re.S)
    txt = txt.strip()
    m = re.match(r"(\d+)\s*\{\s*(.*?)\s*\}", txt, flags=re.S)
    if m:  # uniform: N{value}
        n = int(m.group(1))
        v = m.group(2)
        if v.startswith("("):
            vec = [float(t) for t in v.strip("()").split()]
            return np.tile(vec, (n, 1))
        return np.full(n, float(v))
    m = re.match(r"(\d+)\s*\((.*)\)\s*$", txt, flags=re.S)
    if not m:
        raise ValueError("cannot parse " + path)
    n = int(m.group(1))
    body = m.group(2)
    if n == 0:
        return np.zeros(0)
    if "(" in body:
        vals = np.array(re.findall(_num, body), dtype=float)
        return vals.reshape(n, -1)
    vals = np.array(body.split(), dtype=float)
    return vals


def time_dirs(case):
    """Sorted (time, name) of the numeric time folders of a case"""
    out = []
    for d in os.listdir(case):
        try:
            t = float(d)
        except ValueError:
            continue
        if os.path.isdir(os.path.join(case, d)):
            out.append((t, d))
    return sorted(out)
