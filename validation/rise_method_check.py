#!/usr/bin/python3
"""The 50 %-rise LE estimate (Eq 4.6–4.7, App H edge rules) in plain Python, independent of controller/measure's
rise_50 (which `stc measure` scores), on a plant-only run, against the plant's truth at the shadowgraph's 500
frames/s (Table 4.2's e_RMS).
    validation/rise_method_check.py RUN.h5 [--skip S]
The run: e.g. a run like 4.10 — the ramp through an APRBS of angles after formation:
    stc plant run --rate-hz 10000 --p0-psia 23.64 --t0-R 520 --ramp-program "$(validation/rise_method_check.py --program)" -o r.h5"""
import argparse

import numpy as np
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ""))  # validation/rig_tables.py
from rig_tables import X_IN as X, station_psia  # noqa: E402

# App D's APRBS (docs/reference.md): the first 30 levels from state [1, 0, 0, 0] with c = [1, -1, 1, 2].
APRBS = [1, 0, 0, 3, 0, 2, 0, 4, 1, 1, 4, 2, 1, 0, 4, 4, 2, 2, 2, 0, 4, 0, 0, 4, 2, 3, 0, 2, 4, 3]
# Five ramp angles inside the range that keeps the LE in view of the floor stations (≤ 17.26 in) through the
# noise's excursions (±D): at 16° the LE sits at 15.2 in and its excursions leave the station range, where App H's
# "no crossing → 0" rule turns each such frame into a 15-in error.
LEVELS_DEG = [16.5, 17.0, 18.0, 19.0, 19.5]


def program():
    items = ["0:17"]  # formation and settling first
    for k, lvl in enumerate(APRBS):
        items.append(f"{1.0 + 0.1 * k:g}:{LEVELS_DEG[lvl]:g}")
    return ",".join(items)


def rise_le(p, xi=0.5):
    """Eq 4.6–4.7 on the 13 floor stations: the first crossing of P_1 + xi (P_max − P_1), linear between stations;
    no crossing → 0, a crossing at station 1 → 24 (App H)."""
    p = p[:13]
    if p.max() <= p[0]:  # the rise is already complete at station 1 (App H: a crossing at station 1 → 24)
        return 24.0
    target = p[0] + xi * (p.max() - p[0])
    for i in range(1, 13):
        if p[i] >= target:
            w = (target - p[i - 1]) / (p[i] - p[i - 1])
            return X[i - 1] + w * (X[i] - X[i - 1])
    return 0.0


ap = argparse.ArgumentParser()
ap.add_argument("run", nargs="?")
ap.add_argument("--skip", type=float, default=1.0)
ap.add_argument("--program", action="store_true", help="print the ramp program and exit")
a = ap.parse_args()
if a.program:
    print(program())
    sys.exit(0)
import h5py  # noqa: E402

f = h5py.File(a.run, "r")
rate = float(f.attrs["sample_rate_hz"])
t = f["time_s"][:]
volts = f["readings/volts"][:]
p = station_psia(volts)
x_true = f["truth/x_le_in"][:]
x_meas = np.array([rise_le(row) for row in p])
step = int(round(rate / 500.0))  # the shadowgraph's 500 frames/s
sel = np.where(t >= a.skip)[0][::step]
e = x_meas[sel] - x_true[sel]
print(f"{len(sel)} frames at 500/s after {a.skip} s: e_RMS {np.sqrt(np.mean(e ** 2)):.3f} in, bias {np.mean(e):+.3f} in; "
      f"truth range {x_true[sel].min():.2f}..{x_true[sel].max():.2f} in")
view = x_true[sel] <= X[12]
ev = e[view]
print(f"  frames with the truth inside the floor stations (<= {X[12]:.2f} in): {view.sum()}, e_RMS {np.sqrt(np.mean(ev ** 2)):.3f} in, "
      f"bias {np.mean(ev):+.3f} in; outside: {(~view).sum()}")
