#!/usr/bin/python3
"""Writes tests/analysis/fixtures/wilcoxon.txt: paired samples and the two-sided p-value of
scipy.stats.wilcoxon(a, b) with its default arguments (Debian's python3-scipy). One case per
line: `p n a_1 .. a_n b_1 .. b_n`, numbers printed round-trip exact (repr)."""
import sys
import warnings

import numpy as np
from scipy import stats

warnings.simplefilter("ignore")
rng = np.random.default_rng(20140101)
cases = []
# Small n, continuous (exact distribution), with and without a shift.
for n in (1, 2, 5, 9, 10, 17, 25, 26, 40, 50):
    for shift in (0.0, 0.3, 1.0):
        a = rng.normal(size=n)
        cases.append((a + shift + rng.normal(size=n) * 0.5, a))
# Small n with tied magnitudes, no zeros (scipy 1.10 stays exact, r_plus truncated).
for n in (6, 12, 30, 50):
    b = rng.normal(size=n)
    d = rng.choice([-2.0, -1.0, 1.0, 2.0, 3.0], size=n)
    cases.append((b + d, b))
# Zeros switch to the normal approximation; ties corrected.
for n in (8, 20, 45):
    b = np.round(rng.normal(size=n), 1)
    d = rng.choice([-1.0, 0.0, 1.0, 2.0], size=n)
    d[0] = 0.0
    cases.append((b + d, b))
# Large n: normal approximation, continuous and heavily tied.
for n in (51, 60, 200, 1000):
    b = rng.normal(size=n)
    cases.append((b + 0.05 + rng.normal(size=n) * 0.5, b))
    cases.append((b + np.round(rng.normal(0.1, 1.0, size=n)), b))
out = []
for a, b in cases:
    d = a - b
    if np.all(d == 0):
        continue
    p = stats.wilcoxon(a, b).pvalue
    out.append(" ".join([repr(float(p)), str(len(a))] + [repr(float(x)) for x in a] +
                        [repr(float(x)) for x in b]))
open(sys.argv[1], "w").write("\n".join(out) + "\n")
