"""IOFields of the time folders of a case.

    readField(path)       numpy array of an IOField/IOList (ascii or
                          binary; N(...) or uniform N{value}): (N,) for
                          scalars and labels, (N, 3) for vectors
    timeDirs(case, need)  sorted (time, name) of the case's time folders
                          (with the file need, e.g. "grains/positions")
    latestTime(case, need)
    grainsAtRest(src, dst)
                          the grains of a time folder as a 0/grains at
                          rest (zero U and omega)
"""
import os
import re

import numpy as np

from .dictionary import writeDict

_LIST = re.compile(rb"(?:^|\s)(\d+)\s*([({])")


def _header(raw):
    """(format, class) of a field file and the offset after its FoamFile"""
    m = re.search(rb"FoamFile\s*\{(.*?)\}", raw, flags=re.S)
    if not m:
        return "ascii", "", 0
    head = m.group(1).decode("latin-1")
    fmt = re.search(r"format\s+(\w+)", head)
    cls = re.search(r"class\s+(\w+)", head)
    return (fmt.group(1) if fmt else "ascii", cls.group(1) if cls else "",
            m.end())


def _components(cls):
    if "vector" in cls.lower():
        return 3
    if "tensor" in cls.lower():
        return 9
    return 1


def readField(path, nCmpt=None, dtype=None):
    """An IOField as an array (see the module's description).  nCmpt and
    dtype default to the header's class (binary labels: int32)."""
    with open(path, "rb") as f:
        raw = f.read()
    fmt, cls, pos = _header(raw)
    nc = nCmpt or _components(cls)
    body = re.sub(rb"//[^\n]*", b"", raw[pos:]) if fmt != "binary" \
        else raw[pos:]
    if fmt != "binary":
        body = re.sub(rb"/\*.*?\*/", b"", body, flags=re.S)
    m = _LIST.search(body)
    if not m:
        raise ValueError("%s: no list found" % path)
    n = int(m.group(1))
    start = m.end()
    if m.group(2) == b"{":                       # uniform: N{value}
        value = body[start:body.index(b"}", start)].decode()
        v = np.array(value.replace("(", " ").replace(")", " ").split(),
                     dtype=float)
        return np.tile(v, (n, 1)) if len(v) > 1 else np.full(n, v[0])
    if n == 0:
        return np.zeros((0, nc)) if nc > 1 else np.zeros(0)
    if fmt == "binary":
        if dtype is None:
            dtype = "i4" if "label" in cls.lower() else "f8"
        a = np.frombuffer(body, dtype=dtype, count=n*nc, offset=start)
    else:
        end = body.rindex(b")")
        a = np.array(body[start:end].replace(b"(", b" ")
                     .replace(b")", b" ").split(), dtype=float)
        nc = len(a)//n
        a = a[:n*nc]
    return a.reshape(n, nc) if nc > 1 else a.copy()


def timeDirs(case, need=None):
    """Sorted (time, name) of the numeric folders of a case (holding the
    file or folder need, when given)"""
    out = []
    for d in os.listdir(case):
        try:
            t = float(d)
        except ValueError:
            continue
        p = os.path.join(case, d)
        if os.path.isdir(p) and (need is None
                                 or os.path.exists(os.path.join(p, need))):
            out.append((t, d))
    return sorted(out)


def latestTime(case, need=None):
    """Name of the latest time folder (None without one)"""
    times = timeDirs(case, need)
    return times[-1][1] if times else None


GRAIN_STATE = ("positions", "d", "rho", "species", "id")


def grainsAtRest(src, dst):
    """The grains of the time folder src (<time>/grains) written to dst (a
    0/grains folder) with zero velocities and spins, the other restart
    fields dropped: the start of a bed at rest (contact springs restart
    from zero)"""
    os.makedirs(dst, exist_ok=True)
    name = os.path.basename(os.path.dirname(os.path.abspath(src)))
    for f in GRAIN_STATE:
        with open(os.path.join(src, f)) as fi:
            text = fi.read()
        with open(os.path.join(dst, f), "w") as fo:
            fo.write(text.replace('"%s/' % name, '"0/'))
    n = len(readField(os.path.join(src, "d")))
    for f in ("U", "omega"):
        writeDict(os.path.join(dst, f), "%d\n(\n%s)\n" % (n, "(0 0 0)\n"*n),
                  cls="vectorField")
    for f in os.listdir(dst):
        if f not in GRAIN_STATE + ("U", "omega"):
            os.remove(os.path.join(dst, f))
    return n
