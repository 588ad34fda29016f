#!/usr/bin/env python3
"""The reduced plant's deviation from the quasi-1D plant on held-out scenarios, written to
validation/reduced/deviation.md:

    validation/reduced/compare_plants.py [--stc build/default/app/stc] [--work build/default/reduced]

1. validation/reduced/heldout_open_loop.yaml, open loop, noise off: the truth x_LE and P_BP (station 14)
   trajectories of both plants, sample by sample (RMS and largest difference), and the steady x_LE after each step.
2. scenarios/campaigns/closed_loop_base.yaml (integral loop, x_Des 12 -> 14 in, hole at 3 s), noise on, three
   seeds each: the campaign metrics (e_RMS, overshoot, steady error) and the LE's standard deviation.
3. scenarios/campaigns/mc100.yaml and mc100_reduced.yaml: the same 100 Monte Carlo runs on each plant, the
   campaign metrics' mean / p5 / p95 (`stc sweep --json`).
"""
import argparse, json, os, re, subprocess, sys
import numpy as np
import h5py

ap = argparse.ArgumentParser()
ap.add_argument("--stc", default="build/default/app/stc")
ap.add_argument("--work", default="build/default/reduced")
ap.add_argument("--out", default="validation/reduced/deviation.md")
a = ap.parse_args()
os.makedirs(a.work, exist_ok=True)

def variant(src, model, seed=None):
    text = open(src).read()
    name = re.search(r"^name: (\S+)", text, re.M).group(1)
    text = re.sub(r"^name: .*$", f"name: {name}-{model}", text, flags=re.M)
    if seed is not None:
        text = re.sub(r"^seed: .*$", f"seed: {seed}", text, flags=re.M)
    text += f"\nplant: {{model: {'quasi1d' if model == 'q1d' else 'reduced'}}}\n"
    path = f"{a.work}/{os.path.basename(src)[:-5]}-{model}-{seed}.yaml"
    open(path, "w").write(text)
    return path

def run(scenario):
    log = scenario[:-5] + ".h5"
    out = subprocess.run([a.stc, "run", scenario, "-o", log, "--json"], check=True, capture_output=True, text=True).stdout
    return log, json.loads(out)

lines = ["# The reduced plant against the quasi-1D plant on held-out scenarios", "",
         "Written by `validation/reduced/compare_plants.py` (rerun it after `validation/reduced/make_reduced_model.py`).", ""]

# 1. open loop
logs = {m: run(variant("validation/reduced/heldout_open_loop.yaml", m))[0] for m in ("q1d", "red")}
d = {m: h5py.File(logs[m], "r") for m in logs}
t = d["q1d"]["time_s"][:]
xq, xr = d["q1d"]["truth/x_le_in"][:], d["red"]["truth/x_le_in"][:]
pq, pr = d["q1d"]["truth/p_bp_psia"][:], d["red"]["truth/p_bp_psia"][:]
m = t >= 0.5
dx, dp = (xr - xq)[m], (pr - pq)[m]
lines += ["## 1. Open loop, noise off (`validation/reduced/heldout_open_loop.yaml`)", "",
          "P0 22.5 psia, T0 510 R, ramp 17.25 / 18.75 / 16.25 / 18 deg, hole open at 3.5 s. From the end of the tare:", "",
          "| quantity | RMS difference | largest difference |", "|---|---|---|",
          f"| x_LE (in) | {np.sqrt(np.mean(dx**2)):.3f} | {np.max(np.abs(dx)):.3f} |",
          f"| P_BP (psia) | {np.sqrt(np.mean(dp**2)):.4f} | {np.max(np.abs(dp)):.4f} |", "",
          "| window (s) | x_LE quasi-1D (in) | x_LE reduced (in) | difference (in) |", "|---|---|---|---|"]
for a0, b0 in ((1.3, 1.5), (2.3, 2.5), (3.3, 3.5), (4.3, 4.5), (5.8, 6.0)):
    w = (t >= a0) & (t < b0)
    lines.append(f"| {a0}-{b0} | {xq[w].mean():.3f} | {xr[w].mean():.3f} | {xr[w].mean() - xq[w].mean():+.3f} |")
lines.append("")

# 2. closed loop with noise, three seeds
rows = []
for seed in (11, 12, 13):
    for mdl in ("q1d", "red"):
        log, rep = run(variant("scenarios/campaigns/closed_loop_base.yaml", mdl, seed))
        summ = json.loads(subprocess.run([a.stc, "summary", log, "--json"], check=True, capture_output=True, text=True).stdout)
        with h5py.File(log, "r") as f:
            tt = f["time_s"][:]; x = f["truth/x_le_in"][:]
        rows.append((seed, mdl, summ.get("e_rms_truth_vs_des_in", float("nan")), summ.get("e_rms_meas_vs_des_in", float("nan")),
                     summ.get("overshoot_max_pct", float("nan")), x[(tt >= 3.5)].mean(), x[(tt >= 1.5) & (tt < 2.0)].std(),
                     rep["wall_s"]))
lines += ["## 2. Closed loop, noise on (`scenarios/campaigns/closed_loop_base.yaml`, seeds 11-13)", "",
          "Integral loop (ki 1.5) closing at 1.5 s, x_Des 12 -> 14 in at 2 s, hole at 3 s. Whole-run e_RMS as `stc summary` gives it.", "",
          "| seed | plant | e_RMS truth vs x_Des (in) | e_RMS x_Meas vs x_Des (in) | overshoot (%) | mean x_LE after 3.5 s (in) | x_LE sigma 1.5-2 s (in) | wall (s) |",
          "|---|---|---|---|---|---|---|---|"]
for r in rows:
    lines.append(f"| {r[0]} | {'quasi-1D' if r[1] == 'q1d' else 'reduced'} | {r[2]:.3f} | {r[3]:.3f} | {r[4]:.1f} | {r[5]:.3f} | {r[6]:.3f} | {r[7]:.3f} |")
q = np.array([r[2:7] for r in rows if r[1] == "q1d"]); rd = np.array([r[2:7] for r in rows if r[1] == "red"])
lines += ["", "Mean over the seeds, reduced minus quasi-1D: " +
          ", ".join(f"{n} {v:+.3f}" for n, v in zip(["e_RMS truth", "e_RMS meas", "overshoot %", "x_LE after 3.5 s", "sigma x_LE"],
                                                    rd.mean(axis=0) - q.mean(axis=0))), ""]
# 3. the same Monte Carlo campaign on both plants
def sweep(campaign, out):
    if os.path.exists(out):
        os.remove(out)  # a results file's runs would be skipped
    return json.loads(subprocess.run([a.stc, "sweep", campaign, "-o", out, "-j", "2", "--quiet", "--json"],
                                     check=True, capture_output=True, text=True).stdout)["summary"]
camp = {m: sweep(f"scenarios/campaigns/{c}.yaml", f"{a.work}/{c}.h5") for m, c in (("q1d", "mc100"), ("red", "mc100_reduced"))}
lines += ["## 3. A campaign on both plants (`scenarios/campaigns/mc100.yaml` and `mc100_reduced.yaml`)", "",
          "The same 100 Monte Carlo runs (P0, T0, hole size and time, loop gain, per-run seeds) on each plant",
          "(`stc sweep CAMPAIGN -o RESULTS.h5 -j 2 --json`). e_RMS counted from the moment the loop closes.", "",
          "| metric | quasi-1D mean / p5 / p95 | reduced mean / p5 / p95 |", "|---|---|---|"]
for key, fmt in (("e_rms_truth_in", ".2f"), ("e_rms_meas_in", ".2f"), ("overshoot_max_pct", ".0f"), ("steady_error_in", ".2f")):
    cell = lambda st: " / ".join(format(st[key][q], fmt) for q in ("mean", "p5", "p95"))
    lines.append(f"| {key} | {cell(camp['q1d'])} | {cell(camp['red'])} |")
lines += [f"| unstarts (worst run) | {camp['q1d']['unstarts']['worst']:g} | {camp['red']['unstarts']['worst']:g} |", ""]
open(a.out, "w").write("\n".join(lines) + "\n")
print("\n".join(lines))
