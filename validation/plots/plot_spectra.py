#!/usr/bin/python3
"""Transducer spectra of a plant-only run at 10 kHz (stc plant run --rate-hz 10000 ... -o RUN.h5): Welch PSDs of
the stations upstream and downstream of the mean LE (the dissertation's Fig 4.8 observation: downstream
stations carry more power above 1 kHz), and each station's σ normalised by station 1 (the σ spike where the
LE crosses, App H). Uses the readings turned back to psia by Table G.1, after `--skip` seconds of settling.
    validation/plots/plot_spectra.py RUN.h5 OUT.png [--skip 0.6]"""
import argparse

import h5py
import matplotlib
import numpy as np
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))  # validation/rig_tables.py
from rig_tables import X_IN as X, station_psia  # noqa: E402
from scipy.signal import welch

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


ap = argparse.ArgumentParser()
ap.add_argument("run")
ap.add_argument("png")
ap.add_argument("--skip", type=float, default=0.6)
a = ap.parse_args()
f = h5py.File(a.run, "r")
rate = float(f.attrs["sample_rate_hz"])
t = f["time_s"][:]
keep = t >= a.skip
volts = f["readings/volts"][:][keep]
p = station_psia(volts)
x_le = f["truth/x_le_in"][:][keep]
x_mean = float(np.mean(x_le))
fig, ax = plt.subplots(1, 2, figsize=(11, 4.2))
print(f"mean LE {x_mean:.2f} in (rms {np.std(x_le):.2f} in), {len(x_le)} samples at {rate:g} Hz")
above = []
for i in range(13):  # floor stations (14 is P_BP on the side wall)
    fr, pxx = welch(p[:, i] - p[:, i].mean(), fs=rate, nperseg=1024)
    frac = pxx[fr > 1000].sum() / pxx[fr > 0].sum()
    above.append((X[i], frac, np.sum(pxx[fr > 1000]) * (fr[1] - fr[0])))
    if i in (1, 3, 12, 11):
        ax[0].semilogy(fr, pxx, label=f"station {i + 1} ({X[i]:.1f} in, {'up' if X[i] < x_mean else 'down'}stream)")
ax[0].set_xlabel("f (Hz)")
ax[0].set_ylabel("PSD (psi²/Hz)")
ax[0].legend(fontsize=8)
sig = p[:, :13].std(axis=0)
ax[1].plot(X[:13], sig / sig[0], "o-")
ax[1].axvline(x_mean, color="k", ls="--", label="mean LE")
ax[1].set_xlabel("x (in)")
ax[1].set_ylabel("σ / σ(station 1)")
ax[1].legend()
fig.tight_layout()
fig.savefig(a.png, dpi=110)
up = [pw for x, fr_, pw in above if x < x_mean - 1.2]
down = [pw for x, fr_, pw in above if x > x_mean + 1.2]
print("power above 1 kHz (psi²): upstream mean %.3g, downstream mean %.3g, ratio %.1f" % (np.mean(up), np.mean(down), np.mean(down) / np.mean(up)))
sd = sig[[i for i in range(13) if X[i] > x_mean + 2.4]]
k_spike = int(np.argmax(sig))
print("sigma/station1:", " ".join(f"{v:.2f}" for v in sig / sig[0]))
print(f"spike at station {k_spike + 1} ({X[k_spike]:.2f} in): {sig[k_spike] / np.mean(sd):.2f} x the downstream level")
print("wrote", a.png)
