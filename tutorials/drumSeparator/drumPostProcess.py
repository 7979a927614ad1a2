#!/usr/bin/python3
# -----------------------------------------------------------------------------
#   dempsphFoam: drumSeparator tutorial
#
#   drumPostProcess.py: results of the drum separator from the logs of the
#   particleMassFlow function object (postProcessing/massFlow/<t>/*.dat).
#
#     drumPostProcess.py [-label L] [-paper file.csv] [case]
#         plots of one case in <case>/plots/: massInDrum.png (mass fed and
#         in the drum against time, as the paper's figure for BS),
#         massFlowRates.png (removal rates per zone and species),
#         purity.png (PET purity in the SRZ against time: of all removed so
#         far, and of what the last 5 s removed); prints the final balance
#         and the PET purity in the SRZ.  With -paper, purity.png shows the
#         paper's value for the case L (default: the case folder's name).
#
#     drumPostProcess.py -snapshot <time> [case]
#         water, PET and PP of a time folder, plots/snapshot_<time>.png
#
#     drumPostProcess.py -packing [case] [times]
#         the number of fluid particles in the pool below the weir (1 cm
#         below the rim, out to the shell) per lattice volume dx^3 of its
#         volume, and their mean rho/(eps rho0), at each time folder (or
#         the given ones): a pool whose particles pack beyond their
#         density holds more water than its level shows
#         (doc/drumSeparator/validation.md, "Water that packs"); with scipy also the mean of
#         sum_b m_b W_ab/rho_a (per lattice sum of W) over the pool's
#         particles with a full kernel: 1 where the density is what the
#         spacing gives
#
#     drumPostProcess.py -study <dir> [-paper file.csv]
#         for the cases <dir>/<label> (BS, S1 ... S9): <dir>/purity.csv
#         (label, purity_percent, the masses it comes from, paper's purity,
#         the solver's wall time),
#         one plot of removal rates per parameter family (walls, omega,
#         lifters, solid feed, water feed) and a purity bar chart beside
#         the paper's values, in <dir>/plots/.  With -results <archive>,
#         the cases missing in <dir> are taken from <archive>/<label>/
#         (as written by -archive); purity.csv names where each row is from
#         (run, or the archived case).  <dir> may itself be an archive.
#
#     drumPostProcess.py -archive <dir> <archive>
#         the results of each case <dir>/<label> that ran (its joined
#         massFlow log, counts log, drumDict and the solver's wall time) to
#         <archive>/<label>/: a few hundred kB per case, enough for -study,
#         so that a study run in parts (on a machine that is not free for
#         the hours the ten cases take) can be collected as one table
#
#   Needs numpy and the project's python/dempsph package; matplotlib for
#   the plots (skipped without it).
# -----------------------------------------------------------------------------

import csv
import glob
import math
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.environ.get("DEMPSPH_PROJECT_DIR") or
                                os.path.join(os.path.dirname(
                                    os.path.abspath(__file__)), "..", ".."),
                                "python"))
from dempsph import cli, dictionary, postProcessing                 # noqa
from dempsph.fields import readField, timeDirs                      # noqa

LOGNAME = "massFlow"

FAMILIES = [
    ("walls", "Separating walls", ["BS", "S1"]),
    ("omega", "Rotational velocity", ["BS", "S2", "S3"]),
    ("lifters", "Number of lifters", ["BS", "S4", "S5"]),
    ("solidFeed", "Solid feed rate", ["BS", "S6", "S7"]),
    ("waterFeed", "Water feed rate", ["BS", "S8", "S9"]),
]


# -- Reading ------------------------------------------------------------------

def load(caseDir, which=LOGNAME, fo="massFlow"):
    """One table of a case, the logs of restarts joined in time order (an
    archived case, -archive: the joined log itself)"""
    return postProcessing.table(caseDir, fo, which,
                                fallback=os.path.join(caseDir,
                                                      which + ".dat"))


def col(d, name, default=None):
    if name in d:
        return d[name]
    if default is not None:
        return np.full_like(d["Time"], default)
    raise KeyError(name)


def wallTime(caseDir, log="log.dempsphFoam"):
    """Wall time (s) of the solver runs appended to the case's log (a run
    continued after a stop appends a segment): the sum over the segments
    of the last progress report of each (to its last write time)"""
    fileName = os.path.join(caseDir, log)
    archived = os.path.join(caseDir, "wallTime")
    if not os.path.isfile(fileName) and os.path.isfile(archived):
        with open(archived) as f:
            return float(f.read().split()[0])
    if not os.path.isfile(fileName):
        return float("nan")
    total, last = 0.0, 0.0
    with open(fileName, errors="replace") as f:
        for line in f:
            if line.startswith("Starting time loop"):
                total += last
                last = 0.0
            elif "wall time = " in line:
                hms = line.split("wall time = ")[1].split()[0].split(":")
                try:
                    last = sum(float(v)*60**k
                               for k, v in enumerate(reversed(hms)))
                except ValueError:
                    pass
    return total + last


def summary(caseDir):
    """Final masses (g) and purity of a case."""
    d = load(caseDir)
    if len(d["Time"]) == 0:
        raise RuntimeError("%s: empty log" % caseDir)
    last = {k: v[-1] for k, v in d.items()}
    s = {"time": last["Time"]}
    for sp in ("PET", "PP", "water"):
        for what in ("initial", "fed", "inDrum", "SRZ", "FRZ", "spill",
                     "outOfDomain", "domain"):
            key = sp + "_" + what
            if key in last:
                s[key] = last[key]
    mPet = last.get("PET_SRZ", float("nan"))
    mPp = last.get("PP_SRZ", float("nan"))
    s["purity_percent"] = 100*mPet/(mPet + mPp) if mPet + mPp > 0 \
        else float("nan")
    s["wallTime"] = wallTime(caseDir)
    return s


# -- Particle fields (for snapshots) --------------------------------------------

def snapshot(caseDir, timeName, out=None):
    """Water, PET and PP of one time folder: the cross-section seen from
    the discharge end and the side view (the paper's snapshots)."""
    plt = pyplot()
    if plt is None:
        return
    t = os.path.join(caseDir, timeName)
    xf = readField(os.path.join(t, "fluid", "positions"))
    grains = os.path.join(t, "grains", "positions")
    if os.path.isfile(grains):
        xg = readField(grains)
        sp = readField(os.path.join(t, "grains", "species")).astype(int)
        rho = readField(os.path.join(t, "grains", "rho"))
    else:
        xg, sp, rho = np.zeros((0, 3)), np.zeros(0, int), np.zeros(0)
    fig, (a, b) = plt.subplots(1, 2, figsize=(11, 4.6))
    R = np.sqrt(np.max(xf[:, 1]**2 + xf[:, 2]**2)) if len(xf) else 0.2
    for ax, (i, j) in ((a, (2, 1)), (b, (0, 1))):
        ax.scatter(xf[:, i], xf[:, j], s=1, c="#9ecae1", alpha=0.4,
                   lw=0)
        for mask, c, lab in ((rho > 1000, "tab:red", "PET"),
                             (rho <= 1000, "tab:blue", "PP")):
            ax.scatter(xg[mask, i], xg[mask, j], s=3, c=c, lw=0,
                       label="%s (%d)" % (lab, mask.sum()))
        ax.set_aspect("equal")
        ax.grid(alpha=0.3)
    th = np.linspace(0, 2*np.pi, 200)
    r0 = drumGeometryEntry(caseDir, "radius", 0.2)
    a.plot(r0*np.sin(th), r0*np.cos(th), "k", lw=1)
    a.set_xlabel("z (m)")
    a.set_ylabel("y (m)")
    a.set_title("t = %s s, seen from the discharge end" % timeName)
    a.legend(fontsize=8, loc="lower right", markerscale=3)
    b.set_xlabel("x (m)")
    b.set_title("side view (%d fluid particles)" % len(xf))
    fig.tight_layout()
    out = out or os.path.join(caseDir, "plots", "snapshot_%s.png" % timeName)
    os.makedirs(os.path.dirname(out), exist_ok=True)
    fig.savefig(out, dpi=110)
    plt.close(fig)
    print("drumPostProcess: %s" % out)


def drumGeometryEntry(caseDir, name, default):
    """A scalar entry of constant/drumGeometry (written by drumGeometry.py)."""
    geo = os.path.join(caseDir, "constant", "drumGeometry")
    if os.path.isfile(geo):
        value = dictionary.lookup(dictionary.readDict(geo), "drum/" + name)
        if value is not None:
            return dictionary.scalar(value)
    return default


def timeNames(caseDir):
    """The time folders of a case that hold the fluid, in time order."""
    return [d for _, d in timeDirs(caseDir, os.path.join("fluid",
                                                         "positions"))]


def packing(caseDir, times=None):
    """Fluid particles per lattice volume in the pool below y = weir - 1 cm:
    the segment of the shell's circle below that level, over the length.
    The wall gap (particles keep about dx/2 off the walls) makes it about
    0.9 for water on its lattice."""
    R = drumGeometryEntry(caseDir, "radius", 0.2)
    L = drumGeometryEntry(caseDir, "length", 0.4)
    dx = drumGeometryEntry(caseDir, "dx", None)
    yc = drumGeometryEntry(caseDir, "weirLevel", -0.05) - 0.01
    if dx is None:
        raise RuntimeError("%s: no dx in constant/drumGeometry" % caseDir)
    h = drumGeometryEntry(caseDir, "h", 1.3*dx)
    th = math.acos(-yc/R)
    V = R*R*(th - math.sin(th)*math.cos(th))*L
    rows = []
    for t in times or timeNames(caseDir):
        d = os.path.join(caseDir, t, "fluid")
        x = readField(os.path.join(d, "positions"))
        rho = readField(os.path.join(d, "rho"))
        eps = readField(os.path.join(d, "eps"))
        m = readField(os.path.join(d, "mass"))
        s = (x[:, 0] > 0) & (x[:, 0] < L) & (x[:, 1] < yc)
        rows.append((t, s.sum()*dx**3/V, (rho[s]/eps[s]).mean()/(m[s]/dx**3).mean(), m[s].sum()))
        line = ("t = %s s: %d fluid particles below y = %g m, %.3f per lattice"
                " volume dx^3, rho/(eps rho0) %.4f, water %.2f kg"
                % (t, s.sum(), yc, rows[-1][1], rows[-1][2], rows[-1][3]))
        bulk = summationRatio(x, m, rho, eps, h, dx, s)
        if bulk is not None:
            line += (", bulk sum m W/rho %.4f (%d particles with a full"
                     " kernel)" % bulk)
        print(line)
    return rows


def cubicSplineW(r, h):
    """The cubic spline of the tutorial (support 2h)"""
    q = r/h
    w = np.where(q < 1, 1 - 1.5*q*q + 0.75*q**3,
                 np.where(q < 2, 0.25*(2 - q)**3, 0.0))
    return w/(math.pi*h**3)


def summationRatio(x, m, rho, eps, h, dx, select):
    """Mean of sum_b m_b W_ab/(rho_a sum W dx^3 of the lattice) over the
    selected particles whose kernel is full (centroid offset below 0.02 h
    and eps > 0.999): 1 where the density is what the particle spacing
    gives, below 1 where the water has spread at its density.  None
    without scipy."""
    try:
        from scipy.spatial import cKDTree
    except ImportError:
        return None
    n = int(math.ceil(2*h/dx)) + 1
    g = np.arange(-n, n + 1)*dx
    lx, ly, lz = np.meshgrid(g, g, g, indexing="ij")
    lattice = cubicSplineW(np.sqrt(lx**2 + ly**2 + lz**2), h).sum()*dx**3
    tree = cKDTree(x)
    idx = np.nonzero(select & (eps > 0.999))[0]
    ratios = []
    for i in idx:
        nb = tree.query_ball_point(x[i], 2*h)
        d = x[nb] - x[i]
        w = m[nb]*cubicSplineW(np.sqrt((d*d).sum(axis=1)), h)
        sw = w.sum()
        if np.linalg.norm((w[:, None]*d).sum(axis=0))/(h*sw) < 0.02:
            ratios.append(sw/(lattice*rho[i]))
    if not ratios:
        return None
    return float(np.mean(ratios)), len(ratios)


# -- Plots ----------------------------------------------------------------------

def pyplot():
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        return plt
    except ImportError:
        print("drumPostProcess: matplotlib not found, no plots")
        return None


def recentPurity(d, span=5.0):
    """PET purity (%) of what the SRZ received over the last span seconds,
    at each row (nan before the log covers span, or without SRZ grains)"""
    t = d["Time"]
    pet, pp = d.get("PET_SRZ"), d.get("PP_SRZ")
    out = np.full_like(t, np.nan)
    if pet is None or pp is None:
        return out
    for k, tk in enumerate(t):
        j = np.searchsorted(t, tk - span - 1e-9)
        if tk - span < t[0] - 1e-9 or j >= k:
            continue
        dPet, dPp = pet[k] - pet[j], pp[k] - pp[j]
        if dPet + dPp > 0:
            out[k] = 100*dPet/(dPet + dPp)
    return out


def cumulativePurity(d):
    pet, pp = d.get("PET_SRZ"), d.get("PP_SRZ")
    if pet is None or pp is None:
        return np.full_like(d["Time"], np.nan)
    tot = pet + pp
    with np.errstate(invalid="ignore", divide="ignore"):
        return np.where(tot > 0, 100*pet/np.where(tot > 0, tot, 1), np.nan)


def dress(ax, ylabel, title, fontsize=8):
    """Axis labels (time on x), title, legend and grid of one panel"""
    ax.set_xlabel("t (s)")
    ax.set_ylabel(ylabel)
    ax.set_title(title)
    ax.legend(fontsize=fontsize)
    ax.grid(alpha=0.3)


def save(plt, fig, fileName):
    fig.tight_layout()
    fig.savefig(fileName, dpi=110)
    plt.close(fig)


def plotCase(caseDir, label=None, paperFile=None):
    plt = pyplot()
    d = load(caseDir)
    label = label or os.path.basename(os.path.abspath(caseDir))
    if plt is None or len(d["Time"]) == 0:
        return
    out = os.path.join(caseDir, "plots")
    os.makedirs(out, exist_ok=True)
    t = d["Time"]

    # Mass fed and in the drum (paper: "mass of the generated particles and
    # the mass of the particles inside of the drum")
    fig, (a, b) = plt.subplots(1, 2, figsize=(11, 4.2))
    for sp, c in (("PET", "tab:red"), ("PP", "tab:blue")):
        if sp + "_fed" in d:
            a.plot(t, d[sp + "_fed"], c=c, ls="--", label=sp + " fed")
            a.plot(t, d[sp + "_inDrum"], c=c, label=sp + " in drum")
    dress(a, "mass (g)", "%s: grains fed and in the drum" % label)
    if "water_inDrum" in d:
        b.plot(t, d["water_inDrum"]/1000, c="tab:cyan", label="in drum")
        b.plot(t, (d["water_initial"] + d["water_fed"])/1000, c="k", ls="--",
               label="prefill + fed")
        for z, ls in (("SRZ", ":"), ("FRZ", "-.")):
            if "water_" + z in d:
                b.plot(t, d["water_" + z]/1000, c="tab:cyan", ls=ls,
                       label="removed " + z)
        dress(b, "mass (kg)", "%s: water" % label)
    save(plt, fig, os.path.join(out, "massInDrum.png"))

    # Removal rates (paper: "mass flow rate of the separated particles")
    fig, a = plt.subplots(figsize=(6.5, 4.2))
    for sp, c in (("PET", "tab:red"), ("PP", "tab:blue")):
        for z, ls in (("SRZ", "-"), ("FRZ", "--")):
            key = "%s_%s_rate" % (sp, z)
            if key in d:
                a.plot(t, d[key], c=c, ls=ls, label="%s %s" % (z, sp))
    dress(a, "mass flow rate (g/s)", "%s: removal rates" % label)
    save(plt, fig, os.path.join(out, "massFlowRates.png"))

    # Purity against time: does the run reach a steady state?
    fig, a = plt.subplots(figsize=(6.5, 4.2))
    a.plot(t, cumulativePurity(d), c="tab:green",
           label="all removed so far (the paper's measure)")
    a.plot(t, recentPurity(d), c="tab:green", ls="--",
           label="removed over the last 5 s")
    paper = readPaper(paperFile).get(label)
    if paper is not None:
        a.axhline(paper, c="0.5", ls=":",
                  label="paper, %s at 40 s: %g %%" % (label, paper))
    a.set_ylim(0, 105)
    dress(a, "PET purity in the SRZ (%)", "%s: PET purity in the SRZ" % label)
    save(plt, fig, os.path.join(out, "purity.png"))
    print("drumPostProcess: plots in %s" % out)


def readPaper(fileName):
    paper = {}
    if fileName and os.path.isfile(fileName):
        with open(fileName) as f:
            for row in csv.reader(l for l in f if not l.startswith("#")):
                if row and row[0] != "label":
                    paper[row[0]] = float(row[1])
    return paper


def isRunCase(d):
    """A case folder that ran (not an archive of its results)"""
    return os.path.isdir(os.path.join(d, "system"))


def studyCases(studyDir, resultsDir=None):
    """label -> case folder: the cases of studyDir (run there, or archived
    there by -archive), then those of the archive resultsDir that studyDir
    does not have"""
    cases = {}
    for d in glob.glob(os.path.join(studyDir, "*")):
        if isRunCase(d) or os.path.isfile(os.path.join(d, LOGNAME + ".dat")):
            cases[os.path.basename(d)] = d
    if resultsDir:
        for d in glob.glob(os.path.join(resultsDir, "*")):
            lab = os.path.basename(d)
            if lab not in cases \
               and os.path.isfile(os.path.join(d, LOGNAME + ".dat")):
                cases[lab] = d
    return cases


def caseOrder(labels):
    return sorted(labels, key=lambda s: (s != "BS", len(s), s))


def archive(studyDir, archiveDir):
    """The results of the study's cases, small enough to keep (see the
    usage above)"""
    import shutil
    for lab, d in sorted(studyCases(studyDir).items()):
        if not isRunCase(d):
            continue        # archived already
        out = os.path.join(archiveDir, lab)
        tEnd = None
        for which in (LOGNAME, "counts"):
            logs = sorted(glob.glob(os.path.join(
                d, "postProcessing", "massFlow", "*", which + "*.dat")))
            try:
                table = load(d, which)
            except (RuntimeError, OSError) as e:
                print("drumPostProcess: %s: %s, not archived" % (lab, e))
                break
            # The header of the first log, the rows of all, joined
            with open(logs[0]) as f:
                header = [l for l in f if l.startswith("#")]
            names = [c.strip() for c in header[-1][1:].split("\t")]
            os.makedirs(out, exist_ok=True)
            with open(os.path.join(out, which + ".dat"), "w") as f:
                f.writelines(header)
                for row in zip(*(table[c] for c in names)):
                    f.write("\t".join("%.15g" % v for v in row) + "\n")
            if which == LOGNAME:
                tEnd = table["Time"][-1] if len(table["Time"]) else None
        if tEnd is None:
            continue
        # The case's parameters (and those Allrun -test set, drumDict.Allrun)
        for f in ("drumDict", "drumDict.Allrun"):
            if os.path.isfile(os.path.join(d, "system", f)):
                shutil.copy(os.path.join(d, "system", f), out)
        with open(os.path.join(out, "wallTime"), "w") as f:
            f.write("%.0f  solver wall time (s), summed over its runs, "
                    "to t = %g s\n" % (wallTime(d), tEnd))
        print("drumPostProcess: %s -> %s (t = %g s)" % (lab, out, tEnd))


def study(studyDir, paperFile, resultsDir=None):
    paper = readPaper(paperFile)
    cases = studyCases(studyDir, resultsDir)
    labels = caseOrder(cases)
    results = {}
    for lab in labels:
        try:
            results[lab] = summary(cases[lab])
        except (RuntimeError, OSError) as e:
            print("drumPostProcess: %s: %s" % (lab, e))

    keys = ["PET_SRZ", "PP_SRZ", "PET_FRZ", "PP_FRZ", "PET_fed", "PP_fed",
            "PET_inDrum", "PP_inDrum", "water_initial", "water_fed",
            "water_inDrum", "water_SRZ", "water_FRZ", "water_spill",
            "water_outOfDomain"]
    out = os.path.join(studyDir, "purity.csv")
    with open(out, "w") as f:
        w = csv.writer(f, lineterminator="\n")
        w.writerow(["label", "purity_percent", "time_s"]
                   + [k + "_g" for k in keys]
                   + ["paper_purity_percent", "wall_time_s",
                      "results_from"])
        for lab in labels:
            if lab not in results:
                continue
            r = results[lab]
            pur = r["purity_percent"]
            w.writerow([lab, "nan" if math.isnan(pur) else "%.2f" % pur,
                        "%g" % r["time"]]
                       + ["%.6g" % r.get(k, float("nan")) for k in keys]
                       + ["%g" % paper[lab] if lab in paper else "",
                          "%.0f" % r["wallTime"],
                          "run" if isRunCase(cases[lab]) else cases[lab]])
    print("drumPostProcess: %s" % out)
    with open(out) as f:
        for line in f:
            print("    " + ",".join(line.strip().split(",")[:2]))

    plt = pyplot()
    if plt is None:
        return
    pdir = os.path.join(studyDir, "plots")
    os.makedirs(pdir, exist_ok=True)
    styles = ["-", "--", ":"]
    for key, title, members in FAMILIES:
        present = [m for m in members if m in results]
        if not present:
            continue
        fig, axes = plt.subplots(1, 2, figsize=(11, 4.2), sharey=False)
        for i, lab in enumerate(present):
            d = load(cases[lab])
            for ax, z in zip(axes, ("SRZ", "FRZ")):
                for sp, c in (("PET", "tab:red"), ("PP", "tab:blue")):
                    k = "%s_%s_rate" % (sp, z)
                    if k in d:
                        ax.plot(d["Time"], d[k], c=c, ls=styles[i % 3],
                                label="%s %s %s" % (lab, z, sp))
        for ax, z in zip(axes, ("SRZ", "FRZ")):
            dress(ax, "mass flow rate (g/s)",
                  "%s: removal in the %s" % (title, z), fontsize=7)
        save(plt, fig, os.path.join(pdir, "family_%s.png" % key))

    fig, a = plt.subplots(figsize=(8, 4.2))
    x = np.arange(len(labels))
    ours = [results[l]["purity_percent"] if l in results else np.nan
            for l in labels]
    theirs = [paper.get(l, np.nan) for l in labels]
    a.bar(x - 0.2, ours, 0.4, label="dempsphFoam", color="tab:green")
    a.bar(x + 0.2, theirs, 0.4, label="paper", color="0.6")
    # A missing bar says why: no PET in the SRZ yet (or no result), or no
    # paper value
    for xi, lab, v, ref in zip(x, labels, ours, theirs):
        if np.isnan(v):
            a.text(xi - 0.2, 2,
                   "no PET\nin SRZ" if lab in results else "no\nresult",
                   ha="center", va="bottom", fontsize=6, rotation=90)
        if np.isnan(ref):
            a.text(xi + 0.2, 2, "no paper\nvalue", ha="center", va="bottom",
                   fontsize=6, rotation=90)
    times = sorted(set("%g" % results[l]["time"] for l in results))
    a.set_title("PET purity in the SRZ at t = %s s (paper: 40 s)"
                % ", ".join(times), fontsize=9)
    a.set_xticks(x)
    a.set_xticklabels(labels)
    a.set_ylabel("PET purity in the SRZ (%)")
    a.set_ylim(0, 120)
    a.legend(fontsize=8, loc="upper center", ncol=2)
    a.grid(axis="y", alpha=0.3)
    save(plt, fig, os.path.join(pdir, "purity.png"))
    print("drumPostProcess: plots in %s" % pdir)


def main(argv):
    p = cli.argumentParser("Results of the drum separator from the massFlow"
                           " logs (see the head of drumPostProcess.py)")
    mode = p.add_mutually_exclusive_group()
    mode.add_argument("-packing", action="store_true",
                      help="the pool's particles per lattice volume at the"
                      " time folders of case (or the times given)")
    mode.add_argument("-snapshot", metavar="time",
                      help="water, PET and PP of a time folder")
    mode.add_argument("-study", metavar="dir", nargs="?", const="study",
                      help="purity.csv and plots of the cases dir/<label>")
    mode.add_argument("-archive", nargs=2, metavar=("study", "archive"),
                      help="the results of the study's cases to archive/")
    p.add_argument("-label", help="the case's label (default: the folder's"
                   " name)")
    p.add_argument("-paper", metavar="file.csv", help="the paper's purities")
    p.add_argument("-results", metavar="archive",
                   help="with -study: the cases that dir lacks from here")
    cli.addCase(p, positional=True)
    p.add_argument("times", nargs="*", help="with -packing: the times")
    args = p.parse_args(argv)
    if args.times and not args.packing:
        p.error("times are for -packing only")
    if args.packing:
        packing(args.case, args.times or None)
        return
    if args.snapshot:
        snapshot(args.case, args.snapshot)
        return
    if args.study:
        study(args.study, args.paper, args.results)
        return
    if args.archive:
        archive(*args.archive)
        return
    label, paperFile, caseDir = args.label, args.paper, args.case
    s = summary(caseDir)
    print("drumPostProcess: %s at t = %g s" % (caseDir, s["time"]))
    for sp in ("PET", "PP", "water"):
        keys = [k for k in s if k.startswith(sp + "_")]
        if keys:
            print("    " + ", ".join("%s %.6g g" % (k, s[k]) for k in keys))
    print("    PET purity in the SRZ: %.2f %%" % s["purity_percent"])
    print("    wall time of the solver: %.0f s" % s["wallTime"])
    recent = recentPurity(load(caseDir))
    if len(recent) and not np.isnan(recent[-1]):
        print("    of what the SRZ received over the last 5 s: %.2f %%"
              % recent[-1])
    plotCase(caseDir, label, paperFile)


if __name__ == "__main__":
    main(sys.argv[1:])
