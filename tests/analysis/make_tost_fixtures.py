#!/usr/bin/python3
"""Writes the fixtures of the Monte Carlo verdict's tests (docs/testing.md) from Debian's
python3-scipy, numbers printed round-trip exact (repr):

  FOLDER/wilcoxon_one_sided.txt  `alternative shift p n r_1 .. r_n`: the p-value of
      scipy.stats.wilcoxon(r + shift, alternative=alternative), default arguments otherwise
  FOLDER/tost.txt  `tol p_lower p_higher p_tost_lower p_tost_upper n a_1 .. a_n b_1 .. b_n`: on
      r = (a - b) / b, wilcoxon(r + tol, 'less'), wilcoxon(r - tol, 'greater') (beyond the
      tolerance) and the two one-sided tests wilcoxon(r + tol, 'greater'), wilcoxon(r - tol, 'less')
  FOLDER/binomtest.txt  `k n p`: scipy.stats.binomtest(k, n).pvalue (two-sided, p = 1/2)
Usage: make_tost_fixtures.py FOLDER"""
import sys
import warnings

import numpy as np
from scipy import stats

warnings.simplefilter("ignore")
folder = sys.argv[1]
rng = np.random.default_rng(20140102)


def p_of(d, alternative):
    if np.all(d == 0):
        return 1.0  # scipy raises; formation-sim's convention (paired_stats.hpp)
    return float(stats.wilcoxon(d, alternative=alternative).pvalue)


lines = []
samples = []
for n in (1, 2, 3, 5, 8, 12, 20, 35, 50):  # small n, continuous: the exact distribution
    samples.append((rng.normal(0.004, 0.01, size=n), 0.02))
for n in (6, 15, 40):  # tied magnitudes after the shift, no zeros: exact, r_plus truncated
    samples.append((rng.choice([-0.03, -0.01, 0.01, 0.03, 0.05], size=n), 0.02))
for n in (10, 30, 200):  # exact zeros after the shift (r = -shift): the normal approximation
    r = rng.choice([-0.02, -0.01, 0.0, 0.01, 0.02, 0.04], size=n)
    r[0] = -0.02
    samples.append((r, 0.02))
for n in (51, 200, 1000):  # large n, continuous and with heavy ties
    samples.append((rng.normal(0.004, 0.003, size=n), 0.02))
    samples.append((np.round(rng.normal(-0.01, 0.02, size=n), 2), 0.02))
for r, tol in samples:
    for shift in (tol, -tol, 0.0):
        for alternative in ("greater", "less"):
            d = r + shift
            lines.append(" ".join([alternative, repr(float(shift)), repr(p_of(d, alternative)),
                                   str(len(r))] + [repr(float(x)) for x in r]))
open(f"{folder}/wilcoxon_one_sided.txt", "w").write("\n".join(lines) + "\n")

lines = []
cases = []
for n, rel, sd, tol in ((5, 0.004, 0.002, 0.02), (12, 0.015, 0.01, 0.02), (30, -0.03, 0.01, 0.02),
                        (50, 0.0, 0.03, 0.02), (200, 0.0043, 0.001, 0.02),
                        (200, -0.032, 0.3, 0.02), (1000, 0.019, 0.01, 0.02),
                        (60, 0.002, 0.004, 0.005)):
    b = rng.uniform(600.0, 900.0, size=n)
    a = b * (1.0 + rng.normal(rel, sd, size=n))
    cases.append((a, b, tol))
b = np.full(20, 700.0)  # a equal to b in every run: r = 0, the shifted differences all +-tol
cases.append((b.copy(), b, 0.02))
for a, b, tol in cases:
    r = (a - b) / b
    ps = [p_of(r + tol, "less"), p_of(r - tol, "greater"), p_of(r + tol, "greater"),
          p_of(r - tol, "less")]
    lines.append(" ".join([repr(tol)] + [repr(p) for p in ps] + [str(len(a))] +
                          [repr(float(x)) for x in a] + [repr(float(x)) for x in b]))
open(f"{folder}/tost.txt", "w").write("\n".join(lines) + "\n")

lines = []
for n in range(1, 13):
    for k in range(0, n + 1):
        lines.append(f"{k} {n} {stats.binomtest(k, n).pvalue!r}")
for n, ks in ((50, (0, 7, 18, 25, 31)), (92, (0, 6, 40, 86, 92)), (200, (0, 3, 60, 99, 100, 140)),
              (1000, (0, 350, 480, 499, 520)), (5000, (2400, 2460, 2600))):
    for k in ks:
        lines.append(f"{k} {n} {stats.binomtest(k, n).pvalue!r}")
open(f"{folder}/binomtest.txt", "w").write("\n".join(lines) + "\n")
