"""The .dat logs of the function objects,
postProcessing/<name>/<startTime>/<file>.dat.

    readDat(fileName)             column names (the '# Time ...' header) and
                                  rows of one log
    logs(case, name, file)        the logs of a function object, in the order
                                  of their start times
    table(case, name, file)       {column: array}, the logs of restarts joined
                                  (the later run's rows replace the earlier
                                  run's from its first time on)
    stacked(case, name, file)     all rows of all logs as one array, sorted
                                  by time
"""
import glob
import os

import numpy as np


def readDat(fileName):
    """Column names and rows of one .dat file of a function object"""
    names = None
    rows = []
    with open(fileName) as f:
        for line in f:
            if line.startswith("#"):
                parts = [p.strip() for p in line[1:].split("\t")]
                if parts and parts[0] == "Time":
                    names = parts
                continue
            if not line.strip():
                continue
            rows.append([float(v) for v in line.split()])
    if names is None and rows:
        raise RuntimeError("%s: no '# Time' header" % fileName)
    return names, rows


def logs(case, name, file):
    """(startTime, path) of the logs <file>*.dat of the function object
    name (writeFile appends _<time> when a log of that name exists)"""
    out = []
    for d in glob.glob(os.path.join(case, "postProcessing", name, "*")):
        try:
            t0 = float(os.path.basename(d))
        except ValueError:
            continue
        for f in sorted(glob.glob(os.path.join(d, file + "*.dat"))):
            out.append((t0, f))
    return sorted(out)


def table(case, name, file=None, fallback=None):
    """One table of a case, {column: array}: the logs of restarts joined in
    time order (rows of an earlier log at or after the start of a later one
    are dropped, as the later run has recomputed them).  fallback: a
    joined .dat file to read when the case has no logs (an archive)."""
    file = file or name
    found = logs(case, name, file)
    if not found and fallback and os.path.isfile(fallback):
        found = [(0.0, fallback)]
    if not found:
        raise RuntimeError("no %s logs in %s/postProcessing/%s"
                           % (file, case, name))
    names = None
    rows = []
    for _, f in found:
        n, r = readDat(f)
        if n is None:
            continue                # a run that stopped before its first write
        if names is None:
            names = n
        elif n != names:
            raise RuntimeError("%s: columns differ from the first log" % f)
        if r:
            rows = [row for row in rows if row[0] < r[0][0] - 1e-12]
        rows += r
    if names is None:
        raise RuntimeError("%s logs in %s/postProcessing/%s are empty"
                           % (file, case, name))
    data = np.array(rows, dtype=float) if rows else np.zeros((0, len(names)))
    return {c: data[:, i] for i, c in enumerate(names)}


def stacked(case, name, file):
    """All rows of the logs of a function object, sorted by time (an
    empty list of files: None)"""
    files = sorted(glob.glob(os.path.join(case, "postProcessing", name, "*",
                                          file + ".dat")))
    if not files:
        return None
    data = np.vstack([np.loadtxt(f, comments="#", ndmin=2) for f in files])
    return data[np.argsort(data[:, 0])]
