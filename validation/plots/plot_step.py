#!/usr/bin/python3
"""Plot a plant-only run (stc plant run ... -o RUN.h5): ramp command/angle, the LE and P_BP against time.
    validation/plots/plot_step.py RUN.h5 OUT.png [--t0 T] [--t1 T]"""
import argparse

import h5py
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

ap = argparse.ArgumentParser()
ap.add_argument("run")
ap.add_argument("png")
ap.add_argument("--t0", type=float, default=None)
ap.add_argument("--t1", type=float, default=None)
a = ap.parse_args()
f = h5py.File(a.run, "r")
t = f["time_s"][:]
sel = (t >= (a.t0 if a.t0 is not None else t[0])) & (t <= (a.t1 if a.t1 is not None else t[-1]))
fig, ax = plt.subplots(3, 1, sharex=True, figsize=(7, 7))
ax[0].plot(t[sel], f["actuator/phi_cmd_deg"][:][sel], "k--", label="command")
ax[0].plot(t[sel], f["actuator/phi_deg"][:][sel], "C0", label="ramp angle")
ax[0].plot(t[sel], f["actuator/phi_meas_deg"][:][sel], "C1", lw=0.8, label="measured")
ax[0].set_ylabel("phi (deg)")
ax[0].legend()
ax[1].plot(t[sel], f["truth/x_le_in"][:][sel], "C2")
ax[1].set_ylabel("x_LE (in)")
ax[2].plot(t[sel], f["truth/p_bp_psia"][:][sel], "C3", label="P_BP (quasi-1D)")
ax[2].set_ylabel("P_BP (psia)")
ax[2].set_xlabel("t (s)")
title = f"ramp program {f.attrs['ramp_program'].decode()}, P0 {f.attrs['p0_psia']:.2f} psia, noise {f.attrs['noise'].decode()}"
fig.suptitle(title)
fig.tight_layout()
fig.savefig(a.png, dpi=110)
print("wrote", a.png)
