#!/usr/bin/python3
"""The minimum-variance benchmark of beyond_tables.py (harris_sigma) against processes whose answer is known in
closed form. Exit 1 on a mismatch. CTest `python.harris_bound` (part of `make test`, a few seconds)."""
import os
import sys

import numpy as np
from scipy.signal import lfilter

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from beyond_tables import harris_sigma  # noqa: E402

N = 200_000  # the AR fit's relative error on the variance is ~ sqrt(2 / N) = 0.3 %; the tolerance is 2 %
rng = np.random.default_rng(20261217)
e = rng.standard_normal(N)
failures = 0


def check(name, got, want):
    global failures
    ok = abs(got - want) <= 0.02 * want
    failures += not ok
    print(f"{'PASS' if ok else 'FAIL'}: {name}: {got:.4f} against {want:.4f} (2 %)")


# AR(1), y_k = 0.9 y_(k-1) + e_k: the first d MA terms are 0.9^j, so sigma_MV^2 = sum_(j<d) 0.81^j.
y = lfilter([1.0], [1.0, -0.9], e)
for d in (1, 5, 20):
    check(f"AR(1) 0.9, d = {d}", harris_sigma(y, d), np.sqrt((1 - 0.81 ** d) / 0.19))
# MA(1), y_k = e_k + 0.5 e_(k-1): one sample of delay leaves e_k alone; two or more leave all of y.
y = e + 0.5 * np.concatenate([[0.0], e[:-1]])
check("MA(1) 0.5, d = 1", harris_sigma(y, 1), 1.0)
check("MA(1) 0.5, d = 20", harris_sigma(y, 20), np.sqrt(1.25))
sys.exit(1 if failures else 0)
