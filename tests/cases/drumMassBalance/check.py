#!/usr/bin/python3
"""Checks of tests/cases/drumMassBalance: check.py <caseA> <caseB>
(A: uninterrupted run, B: restarted from 0.3 s)."""

import math
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.environ.get("DEMPSPH_PROJECT_DIR") or
                                os.path.join(os.path.dirname(
                                    os.path.abspath(__file__)), "../../.."),
                                "python"))
from dempsph import dictionary, postProcessing  # noqa: E402

A, B = sys.argv[1], sys.argv[2]
sys.path.insert(0, A)
import drumPostProcess as dpp        # noqa: E402 (the tutorial's summary)

failures = []


def check(ok, what):
    if not ok:
        failures.append(what)
        print("  FAILED: " + what)
    return ok


def species(d):
    return sorted({k[:-len("_inDrum")] for k in d if k.endswith("_inDrum")})


def slots(d, s):
    out = []
    for k in d:
        if k.startswith(s + "_") and not k.endswith("_rate"):
            z = k[len(s) + 1:]
            if z not in ("initial", "fed", "inDrum", "imbalance"):
                out.append(z)
    return out


m = postProcessing.table(A, "massFlow")
n = postProcessing.table(A, "massFlow", "counts")
t = m["Time"]
print("logged rows: %d, t = %g .. %g s" % (len(t), t[0], t[-1]))
check(len(t) >= 20, "at least 20 logged rows (got %d)" % len(t))
check(np.array_equal(t, n["Time"]), "massFlow.dat and counts.dat rows agree")

sp = species(m)
print("species: %s" % sp)
check({"water", "PET", "PP"} <= set(sp), "species water, PET and PP logged")

digits = 12                     # writePrecision of system/massFlow
for s in sp:
    z = slots(m, s)
    # numbers: exact
    lhs = n["n_%s_initial" % s] + n["n_%s_fed" % s]
    rhs = n["n_%s_inDrum" % s] + sum(n["n_%s_%s" % (s, q)] for q in z)
    bad = np.nonzero(lhs != rhs)[0]
    check(len(bad) == 0, "%s: numbers initial + fed = in drum + removed at"
          " every row (%d rows differ)" % (s, len(bad)))
    # masses: to the printed precision (each printed value carries half a
    # unit of its 12th digit)
    terms = [m["%s_initial" % s], m["%s_fed" % s], m["%s_inDrum" % s]] + \
        [m["%s_%s" % (s, q)] for q in z]
    scale = np.max(np.abs(np.array(terms)), axis=0)
    resid = terms[0] + terms[1] - terms[2] - sum(terms[3:])
    tol = len(terms)*0.5*10.0**(1 - digits)*np.maximum(scale, 1e-30)
    worst = np.max(np.abs(resid)/tol) if len(t) else 0
    check(worst <= 1, "%s: masses initial + fed = in drum + removed at every"
          " row to the printed precision (worst %.2g of the tolerance)"
          % (s, worst))
    imb = m["%s_imbalance" % s]
    check(np.all(np.abs(imb) <= 1e-9*np.maximum(scale, 1)),
          "%s: imbalance column is round-off (max %.3g g)"
          % (s, np.max(np.abs(imb))))
    print("  %s: final initial %.6g g, fed %.6g g, in drum %.6g g, %s"
          % (s, terms[0][-1], terms[1][-1], terms[2][-1],
             ", ".join("%s %.6g g" % (q, m["%s_%s" % (s, q)][-1])
                       for q in z)))

# purity column
pk = [k for k in m if k.startswith("purity_")]
if check(pk == ["purity_PET_SRZ"], "one purity column purity_PET_SRZ"):
    pet, pp = m["PET_SRZ"], m["PP_SRZ"]
    with np.errstate(invalid="ignore", divide="ignore"):
        expect = np.where(pet + pp > 0, 100*pet/(pet + pp), np.nan)
    pur = m["purity_PET_SRZ"]
    same = np.where(np.isnan(expect), np.isnan(pur),
                    np.abs(pur - expect) <= 1e-9*np.maximum(expect, 1))
    check(np.all(same), "purity = 100 m_PET,SRZ/(m_PET,SRZ + m_PP,SRZ) at"
          " every row")
    s = dpp.summary(A)
    last = pur[-1]
    check((math.isnan(last) and math.isnan(s["purity_percent"]))
          or abs(s["purity_percent"] - last) <= 1e-9*max(last, 1),
          "drumPostProcess.py purity %.6g = last purity %.6g"
          % (s["purity_percent"], last))

# The feed: water by the chunk schedule, grains by the solid rate
geo = {k: float(v) for k, v in dictionary.readDict(
    os.path.join(A, "constant", "drumGeometry"))["drum"].items()
    if k in ("dx", "waterFeedRate", "feedStart", "feedInterval",
             "solidChunkMass")}
dx, Q, t0, dt = geo["dx"], geo["waterFeedRate"], geo["feedStart"], \
    geo["feedInterval"]
mSolid = geo["solidChunkMass"]
k = np.where(t >= t0 - 1e-9, np.floor((t - t0)/dt + 1e-9) + 1, 0)
nWater = np.floor(Q*k*dt/dx**3 + 0.5)
check(np.array_equal(n["n_water_fed"], nWater),
      "water fed = round(Q k interval/dx^3) particles at every row")
check(np.allclose(m["water_fed"], 1e6*nWater*dx**3, rtol=1e-9, atol=1e-9),
      "water fed mass = rho0 dx^3 per particle")
fedSolid = m["PET_fed"] + m["PP_fed"]
due = 1000*mSolid*k
grain = 1000*1350*math.pi/6*0.004**3          # largest grain, g
check(np.all(np.abs(fedSolid - due) <= 2*grain + 0.02*due),
      "grains fed follow the solid feed rate (final %.4g g, due %.4g g)"
      % (fedSolid[-1], due[-1]))
vPet, vPp = m["PET_fed"][-1]/1350, m["PP_fed"][-1]/950
vGrain = math.pi/6*0.4**3                     # largest grain, cm3
check(vPet > 0 and abs(vPet - vPp) <= vGrain + 0.05*max(vPet, vPp),
      "PET and PP fed in equal volumes (%.4g and %.4g cm3)" % (vPet, vPp))

# Restart: the same rows after 0.3 s
mb = postProcessing.table(B, "massFlow")
nb = postProcessing.table(B, "massFlow", "counts")
tb = mb["Time"]
check(len(tb) > 0 and tb[0] > 0.3 - 1e-9, "the restart logs from 0.3 s on")
common = [i for i, ti in enumerate(t) if ti > 0.3 + 1e-9]
check(len(common) == len(tb) and np.allclose(t[common], tb, atol=1e-12),
      "the restart logs the same times (%d and %d rows after 0.3 s)"
      % (len(common), len(tb)))
if len(common) == len(tb):
    for key in n:
        if not np.array_equal(n[key][common], nb[key]):
            check(False, "restart: counts column %s differs" % key)
    worst = 0.0
    for key in m:
        if key == "Time" or key.endswith("imbalance") or key.startswith(
                "purity"):
            continue
        a, b = m[key][common], mb[key]
        rel = np.max(np.abs(a - b)/np.maximum(np.abs(a), 1e-3))
        worst = max(worst, rel)
    check(worst <= 1e-9, "restart: cumulative masses and rates continue"
          " (worst relative difference %.2g)" % worst)

if failures:
    print("FAIL %d check(s): %s" % (len(failures), failures[0]))
    sys.exit(1)
print("PASS drum mass balance closes at %d rows for %s, purity consistent,"
      " feed exact, restart continues" % (len(t), ", ".join(sp)))
