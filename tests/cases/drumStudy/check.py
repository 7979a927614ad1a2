#!/usr/bin/python3
"""Checks of tests/cases/drumStudy: check.py <tutorialCopy> <baseDrumDict>
(the study of Allrun-study -test S1 S4 S9 in <tutorialCopy>/study)."""

import csv
import glob
import math
import os
import sys

sys.path.insert(0, os.path.join(os.environ.get("DEMPSPH_PROJECT_DIR") or
                                os.path.join(os.path.dirname(
                                    os.path.abspath(__file__)), "../../.."),
                                "python"))
from dempsph.dictionary import readDict  # noqa: E402

A, baseDict = sys.argv[1], sys.argv[2]
study = os.path.join(A, "study")
labels = ["S1", "S4", "S9"]
failures = []


def check(ok, what):
    print("  %s: %s" % ("ok" if ok else "FAILED", what))
    if not ok:
        failures.append(what)
    return ok


def entries(fileName):
    """The entries of a dictionary file itself (not what it includes: the
    quick mode's drumDict.Allrun)"""
    return readDict(fileName, includes=False)


def lastRow(caseDir):
    """Last row of the case's massFlow.dat, by column name (read here, not
    with the tutorial's reader that wrote purity.csv)"""
    logs = sorted(glob.glob(os.path.join(
        caseDir, "postProcessing", "massFlow", "*", "massFlow.dat")),
        key=lambda p: float(os.path.basename(os.path.dirname(p))))
    header, last = None, None
    for p in logs:
        with open(p) as f:
            for line in f:
                if line.startswith("# Time"):
                    header = line[1:].split()
                elif line.strip() and not line.startswith("#"):
                    last = [float(v) for v in line.split()]
    if header is None or last is None:
        return None
    return dict(zip(header, last))


# The cases of drumCases.csv (label -> the parameter each one varies)
cases = {}
with open(os.path.join(A, "drumCases.csv")) as f:
    rows = csv.reader(l for l in f if not l.startswith("#"))
    head = next(rows)
    for r in rows:
        cases[r[0]] = dict(zip(head, r))
varied = {"S1": ("separatingWalls", "no"),
          "S4": ("lifters", "2"),
          "S9": ("waterFeedRate", "0.0006")}

# The table's columns as drumDict entries (solid feed in kg/s there)
columns = {"separatingWalls": ("separating_walls", 1),
           "omega": ("omega_rad_per_s", 1),
           "lifters": ("lifters", 1),
           "solidFeedRate": ("solid_feed_g_per_s", 1e-3),
           "waterFeedRate": ("water_feed_m3_per_s", 1)}


def same(a, b):
    try:
        return math.isclose(float(a), float(b), rel_tol=1e-6)
    except (TypeError, ValueError):
        return a == b


base = entries(baseDict)
print("Cases and their geometry")
for lab in labels:
    d = os.path.join(study, lab)
    # What the study wrote (the quick mode's settings are in drumDict.Allrun)
    dd = entries(os.path.join(d, "system", "drumDict"))
    differ = [k for k in base if k not in columns and dd.get(k) != base[k]]
    check(not differ, "%s: drumDict as the base outside the table's"
          " parameters (differ: %s)" % (lab, differ))
    for k, (c, scale) in columns.items():
        want = cases[lab][c]
        if scale != 1:
            want = float(want)*scale
        check(same(dd.get(k), want), "%s: %s %s as in drumCases.csv (got %s)"
              % (lab, k, want, dd.get(k)))
    key, value = varied[lab]
    bs = cases["BS"][columns[key][0]]
    check([k for k, (c, _) in columns.items()
           if not same(cases[lab][c], cases["BS"][c])] == [key]
          and same(dd.get(key), value),
          "%s: varies %s alone, from %s (BS) to %s" % (lab, key, bs, value))
    geo = entries(os.path.join(d, "constant", "drumGeometry"))["drum"]
    check(same(geo.get(key), value),
          "%s: constant/drumGeometry regenerated with %s %s (got %s)"
          % (lab, key, value, geo.get(key)))


def uncommented(fileName):
    with open(fileName) as f:
        return "".join(l.split("//")[0] for l in f)


walls1 = uncommented(os.path.join(study, "S1", "constant", "drumWalls"))
walls4 = uncommented(os.path.join(study, "S4", "constant", "drumWalls"))
check("separatingWalls" not in walls1
      and not os.path.exists(os.path.join(
          study, "S1", "constant", "triSurface", "separatingWalls.stl")),
      "S1: no separating walls in its geometry")
check("separatingWalls" in walls4, "S4: the separating walls are there")

print("study/purity.csv")
with open(os.path.join(study, "purity.csv")) as f:
    table = list(csv.reader(f))
check(table[0][:2] == ["label", "purity_percent"],
      "header starts label, purity_percent (got %s)" % table[0][:2])
check([r[0] for r in table[1:]] == labels,
      "one row per case in order %s (got %s)"
      % (labels, [r[0] for r in table[1:]]))
paper = {}
with open(os.path.join(A, "paperPurity.csv")) as f:
    for r in csv.reader(l for l in f if not l.startswith("#")):
        if r and r[0] != "label":
            paper[r[0]] = r[1]

fed = {}
for r in table[1:]:
    row = dict(zip(table[0], r))
    lab = row["label"]
    last = lastRow(os.path.join(study, lab))
    if not check(last is not None, "%s: massFlow log found" % lab):
        continue
    check(math.isclose(float(row["time_s"]), last["Time"], abs_tol=1e-9),
          "%s: time %s is the log's last (%g)" % (lab, row["time_s"],
                                                   last["Time"]))
    for k in ("PET_SRZ", "PP_SRZ", "PP_FRZ", "PET_fed", "PP_fed",
              "water_fed", "water_inDrum", "water_FRZ"):
        v = float(row[k + "_g"])
        check(math.isclose(v, last[k], rel_tol=1e-5, abs_tol=1e-9),
              "%s: %s %.6g g as in the log (%.6g)" % (lab, k, v, last[k]))
    mPet, mPp = last["PET_SRZ"], last["PP_SRZ"]
    expect = 100*mPet/(mPet + mPp) if mPet + mPp > 0 else float("nan")
    got = float(row["purity_percent"])
    check((math.isnan(expect) and math.isnan(got))
          or abs(got - expect) <= 0.005,
          "%s: purity %s %% = m_PET,SRZ/(m_PET,SRZ + m_PP,SRZ) (%.4g)"
          % (lab, row["purity_percent"], expect))
    check(lab in paper and row["paper_purity_percent"] != ""
          and float(row["paper_purity_percent"]) == float(paper[lab]),
          "%s: the paper's purity %s beside it" % (lab, paper.get(lab)))
    fed[lab] = last["water_fed"]
    wall = float(row.get("wall_time_s", "nan"))
    check(wall > 0, "%s: the solver's wall time %s s reported" % (lab, wall))

# Chunks at 0.1 and 0.19 s of rate x 0.09 s each (27 g in S1), kept to the
# rate within a particle (0.78 g at h = 12 mm): S9 feeds twice the water
# of S1
if "S1" in fed and "S9" in fed and fed["S1"] > 0:
    ratio = fed["S9"]/fed["S1"]
    check(abs(ratio - 2) < 0.06,
          "S9 fed %.1f g of water, S1 %.1f g: ratio %.4f, expected 2"
          % (fed["S9"], fed["S1"], ratio))
    rate = float(cases["S1"]["water_feed_m3_per_s"])
    check(abs(fed["S1"] - 2*0.09*rate*1e6) < 2*0.8,
          "S1 fed %.1f g in two chunks of %.1f g" % (fed["S1"], 0.09*rate*1e6))

print("study/plots")
for p in ("purity.png", "family_walls.png", "family_lifters.png",
          "family_waterFeed.png"):
    f = os.path.join(study, "plots", p)
    check(os.path.isfile(f) and os.path.getsize(f) > 1000, "%s written" % p)

# A study collected in parts: -archive keeps each case's results, and
# -study -results takes the cases a study folder lacks from the archive.
# S4 only from the archive must give the row the full study gave it.
print("drumPostProcess.py -archive, then -study -results")
import shutil
import subprocess
dpp = os.path.join(A, "drumPostProcess.py")
arch = os.path.join(A, "archive")
part = os.path.join(A, "studyPart")
subprocess.run([sys.executable, dpp, "-archive", study, arch], check=True,
               stdout=subprocess.DEVNULL)
for lab in labels:
    size = sum(os.path.getsize(f)
               for f in glob.glob(os.path.join(arch, lab, "*")))
    check(os.path.isfile(os.path.join(arch, lab, "massFlow.dat"))
          and 0 < size < 1e6,
          "%s archived (%d bytes)" % (lab, size))
for lab in ("S1", "S9"):
    shutil.copytree(os.path.join(study, lab), os.path.join(part, lab))
subprocess.run([sys.executable, dpp, "-study", part, "-paper",
                os.path.join(A, "paperPurity.csv"), "-results", arch],
               check=True, stdout=subprocess.DEVNULL)
with open(os.path.join(part, "purity.csv")) as f:
    table2 = list(csv.reader(f))
src = table2[0].index("results_from") if "results_from" in table2[0] else -1
check(src >= 0 and [r[0] for r in table2[1:]] == labels
      and [r[src] for r in table2[1:]]
      == ["run", os.path.join(arch, "S4"), "run"],
      "rows S1 S4 S9, S4 from the archive (%s)"
      % [(r[0], r[src]) for r in table2[1:]])
check(src >= 0 and all(r[:src] == q[:src]
                       for r, q in zip(table[1:], table2[1:])),
      "the archive's rows equal the full study's, every column")

if failures:
    print("FAIL %d checks: %s" % (len(failures), "; ".join(failures)))
    sys.exit(1)
print("PASS Allrun-study -test: %d cases, each varies its own parameter and"
      " regenerates its geometry, purity.csv matches the logs, S9 feeds %.3f"
      " times S1's water, plots written, the archive gives the same rows"
      % (len(labels), fed["S9"]/fed["S1"] if fed.get("S1") else float("nan")))
