#!/usr/bin/env python3
"""Dense output against the stopping path, and the tolerance it allows (BENCHMARKS.md, "Plant speed").

The same plant run (the calibrated plant, noise on, the 17 -> 19 deg ramp step at 1.5 s) is made with
`stc plant run --sampling stop|dense --rtol R` over several seeds, and compared seed by seed (the forcing and
every stream are the same, so the two paths differ only by the integration):

  - the LE's mean and standard deviation over the settled second after the step (truth x_LE);
  - t63 of the seed-averaged step response (from the mean before to the mean after, less the actuator's delay);
  - the station pressures' spectra (truth p_station, Welch), in octave bands up to 2 kHz (10 kHz runs) or
    up to 250 Hz (1 kHz runs): the band power summed over the stations, its ratio averaged over the seeds.

Usage:
  validation/speed/dense_output.py --stc build/default/app/stc [--seeds 8] [--rate-hz 1000 10000]
      [--rtol 1e-3 ...] [--reference-rtol 1e-5] [--json OUT.json] [--markdown OUT.md]
Exit status: 0; 2 for bad arguments. The criteria: mean within 0.02 in, std within 2 %, t63
within 1 ms, every band within 5 %; the verdict is printed, not enforced (this is a measurement).
"""
import argparse
import concurrent.futures as cf
import json
import os
import subprocess
import sys
import tempfile

import h5py
import numpy as np
from scipy import signal

STEP_S, END_S, DELAY_S = 1.5, 3.5, 0.018
PROGRAM = "0:17,1.5:19"


def run(stc, sampling, rtol, seed, rate, folder, max_step_ms=1.0):
    out = os.path.join(folder, f"{sampling}_{rtol:g}_{seed}_{int(rate)}_{max_step_ms:g}.h5")
    cmd = [stc, "plant", "run", "--ramp-program", PROGRAM, "--duration", str(END_S), "--seed", str(seed),
           "--rate-hz", str(int(rate)), "--sampling", sampling, "--rtol", repr(rtol), "--max-step-ms",
           repr(max_step_ms), "-o", out, "--json"]
    res = subprocess.run(cmd, capture_output=True, text=True, check=True)
    info = json.loads(res.stdout)
    with h5py.File(out, "r") as f:
        t = f["time_s"][()]
        x = f["truth/x_le_in"][()]
        p = f["truth/p_station_psia"][()]
    os.remove(out)
    return {"t": t, "x": x, "p": p, "wall_s": info.get("wall_s"), "rtf": info.get("rtf")}


def octave_bands(rate):
    top = 2000.0 if rate >= 10000 else 250.0
    edges = [top * 2 ** (k + 0.5) for k in range(-6, 1)]  # upper edge of the top band: top * sqrt(2)
    return [(lo, hi) for lo, hi in zip(edges[:-1], edges[1:])]


def band_powers(p, rate):
    f, s = signal.welch(p - p.mean(axis=0), fs=rate, nperseg=int(rate * 0.2), axis=0)  # 5 Hz bins
    return np.array([s[(f >= lo) & (f < hi)].sum(axis=0) for lo, hi in octave_bands(rate)])  # bands x stations


def stats(r, rate):
    t, x = r["t"], r["x"]
    after = (t >= END_S - 1.0)
    return {"mean": float(x[after].mean()), "std": float(x[after].std()),
            "bands": band_powers(r["p"][after], rate)}


def t63_ms(runs):
    t = runs[0]["t"]
    x = np.mean([r["x"] for r in runs], axis=0)
    before = x[(t >= STEP_S - 0.5) & (t < STEP_S)].mean()
    after = x[t >= END_S - 1.0].mean()
    target = before + 0.632 * (after - before)
    sign = 1.0 if after > before else -1.0
    k = np.argmax((t > STEP_S) & (sign * (x - target) >= 0))
    return 1e3 * (t[k] - STEP_S - DELAY_S)


def compare(a_runs, b_runs, rate):
    """b against a, seed by seed."""
    sa = [stats(r, rate) for r in a_runs]
    sb = [stats(r, rate) for r in b_runs]
    d_mean = [b["mean"] - a["mean"] for a, b in zip(sa, sb)]
    r_std = [b["std"] / a["std"] - 1.0 for a, b in zip(sa, sb)]
    # Band power summed over the stations (those ahead of the LE have none: the supersonic core is steady).
    bands = np.mean([b["bands"].sum(axis=1) / a["bands"].sum(axis=1) for a, b in zip(sa, sb)], axis=0) - 1.0
    return {
        "mean_diff_in": float(np.mean(d_mean)), "mean_diff_max_in": float(np.max(np.abs(d_mean))),
        "std_rel": float(np.mean(r_std)), "std_rel_max": float(np.max(np.abs(r_std))),
        "std_pooled_rel": float(np.mean([b["std"] for b in sb]) / np.mean([a["std"] for a in sa]) - 1.0),
        "t63_a_ms": t63_ms(a_runs), "t63_b_ms": t63_ms(b_runs),
        "bands_hz": [f"{lo:.0f}-{hi:.0f}" for lo, hi in octave_bands(rate)],
        "band_rel": [float(v) for v in bands],
        "le_std_in": float(np.mean([a["std"] for a in sa])), "le_mean_in": float(np.mean([a["mean"] for a in sa])),
    }


def verdict(c):
    ok = (abs(c["mean_diff_in"]) <= 0.02 and abs(c["std_pooled_rel"]) <= 0.02 and
          abs(c["t63_b_ms"] - c["t63_a_ms"]) <= 1.0 and max(abs(v) for v in c["band_rel"]) <= 0.05)
    return "PASS" if ok else "FAIL"


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--stc", required=True)
    ap.add_argument("--seeds", type=int, default=8)
    ap.add_argument("--rate-hz", type=float, nargs="+", default=[1000.0, 10000.0])
    ap.add_argument("--rtol", type=float, nargs="+", default=[1e-3])
    ap.add_argument("--reference-rtol", type=float, default=0.0, help="also compare each against a tight stop run")
    ap.add_argument("--max-step-ms", type=float, nargs="+", default=[1.0], help="dense output's step caps to try")
    ap.add_argument("--json")
    ap.add_argument("--markdown")
    ap.add_argument("--jobs", type=int, default=2)
    try:
        a = ap.parse_args()
    except SystemExit as e:
        sys.exit(2 if e.code else 0)
    if a.seeds < 2 or any(r not in (1000.0, 10000.0) for r in a.rate_hz) or any(not 0 < r < 1 for r in a.rtol):
        print("dense_output.py: --seeds >= 2, --rate-hz 1000|10000, 0 < rtol < 1", file=sys.stderr)
        sys.exit(2)
    seeds = list(range(1, a.seeds + 1))
    results, lines = [], []
    with tempfile.TemporaryDirectory() as folder, cf.ThreadPoolExecutor(a.jobs) as pool:
        def batch(sampling, rtol, rate, max_step_ms=1.0):
            return list(pool.map(lambda s: run(a.stc, sampling, rtol, s, rate, folder, max_step_ms), seeds))
        for rate in a.rate_hz:
            ref = batch("stop", a.reference_rtol, rate) if a.reference_rtol > 0 else None
            for rtol in a.rtol:
                stop = batch("stop", rtol, rate)
                rows = []
                if ref is not None:
                    rows.append((f"stop vs stop {a.reference_rtol:g}", compare(ref, stop, rate), stop))
                for h in a.max_step_ms:
                    dense = batch("dense", rtol, rate, h)
                    rows.append((f"dense {h:g} ms vs stop", compare(stop, dense, rate), dense))
                    if ref is not None:
                        rows.append((f"dense {h:g} ms vs stop {a.reference_rtol:g}", compare(ref, dense, rate), dense))
                for what, c, runs in rows:
                    c.update(rate_hz=rate, rtol=rtol, what=what, verdict=verdict(c),
                             wall_stop_s=float(np.mean([r["wall_s"] for r in stop])),
                             wall_s=float(np.mean([r["wall_s"] for r in runs])))
                    results.append(c)
                    line = (f"| {rate:.0f} | {rtol:g} | {what} | {c['mean_diff_in']:+.4f} ({c['mean_diff_max_in']:.4f}) | "
                            f"{100 * c['std_pooled_rel']:+.2f} ({100 * c['std_rel_max']:.1f}) | "
                            f"{c['t63_a_ms']:.1f} / {c['t63_b_ms']:.1f} | "
                            f"{max(abs(v) for v in c['band_rel']) * 100:.1f} | {c['wall_s']:.2f} | {c['verdict']} |")
                    lines.append(line)
                    print(line, flush=True)
    header = ("| rate Hz | rtol | comparison (b vs a) | LE mean b-a, in (max over seeds) | LE std b/a-1, % "
              "(max) | t63 a / b, ms | worst band, % | b's wall s per run | verdict |\n|---|---|---|---|---|---|---|---|---|")
    if a.markdown:
        with open(a.markdown, "w") as f:
            f.write(header + "\n" + "\n".join(lines) + "\n")
    if a.json:
        with open(a.json, "w") as f:
            json.dump(results, f, indent=1)


if __name__ == "__main__":
    main()
