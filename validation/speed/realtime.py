#!/usr/bin/env python3
"""The paced loop's timing, from stc-rig runs on the sim backend (BENCHMARKS.md, "Plant speed", real time).

Runs `stc-rig SCENARIO -o LOG` for each scenario given (validation/speed/rt_1khz.yaml, rt_10khz.yaml: 60 s at
SCHED_FIFO 80, memory locked; without root the FIFO request fails and the run says so), then reads each log's
loop datasets and prints one row per run:

  - overruns (loop/flags bit 1) and late wakes (bit 2);
  - the tick's wall time, wake to the end of its write (loop/exec_s): p50 / p99.9 / max, µs;
  - the tick's CPU time on the loop's thread (loop/exec_cpu_s): p99.9 / max, µs; what the code spends;
  - the wake's lateness (loop/wake_latency_s): p99.9 / max, µs; what the machine does;
  - the criterion: the worst tick's CPU time at most half the tick.

Usage:
  validation/speed/realtime.py --rig build/default/app/stc-rig [--runs 2] SCENARIO.yaml ...
  validation/speed/realtime.py --logs RUN.h5 ...        (summarise logs already written)
Exit status 0; 2 for bad arguments (the criterion is printed, not enforced: this is a measurement).
"""
import argparse
import os
import subprocess
import sys
import tempfile

import h5py
import numpy as np


def summary(log):
    with h5py.File(log, "r") as f:
        flags = f["loop/flags"][()]
        exec_s = f["loop/exec_s"][()]
        cpu_s = f["loop/exec_cpu_s"][()]
        wake_s = f["loop/wake_latency_s"][()]
        t = f["time_s"][()]
    period = float(np.median(np.diff(t)))
    q = lambda v, p: float(np.quantile(v, p)) * 1e6
    worst_cpu = float(cpu_s.max()) * 1e6
    return {
        "log": log, "samples": int(t.size), "tick_us": period * 1e6,
        "overruns": int(np.count_nonzero(flags & 1)), "late_wakes": int(np.count_nonzero(flags & 2)),
        "exec_p50_us": q(exec_s, 0.5), "exec_p999_us": q(exec_s, 0.999), "exec_max_us": float(exec_s.max()) * 1e6,
        "cpu_p999_us": q(cpu_s, 0.999), "cpu_max_us": worst_cpu,
        "wake_p999_us": q(wake_s, 0.999), "wake_max_us": float(wake_s.max()) * 1e6,
        "pass": worst_cpu <= 0.5 * period * 1e6,
    }


def print_rows(rows):
    print("| run | ticks | overruns | late wakes | tick wall p50 / p99.9 / max, µs | CPU p99.9 / max, µs "
          "| wake latency p99.9 / max, µs | worst CPU ≤ half tick |")
    print("|---|---|---|---|---|---|---|---|")
    for r in rows:
        print(f"| {os.path.basename(r['log'])} | {r['samples']} | {r['overruns']} | {r['late_wakes']} | "
              f"{r['exec_p50_us']:.0f} / {r['exec_p999_us']:.0f} / {r['exec_max_us']:.0f} | "
              f"{r['cpu_p999_us']:.0f} / {r['cpu_max_us']:.0f} | {r['wake_p999_us']:.0f} / {r['wake_max_us']:.0f} | "
              f"{'PASS' if r['pass'] else 'FAIL'} ({r['tick_us'] / 2:.0f} µs) |")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--rig", help="stc-rig to run the scenarios with")
    ap.add_argument("--runs", type=int, default=1, help="runs of each scenario")
    ap.add_argument("--logs", nargs="+", help="summarise these logs instead of running")
    ap.add_argument("scenarios", nargs="*")
    a = ap.parse_args()
    if bool(a.logs) == bool(a.scenarios) or (a.scenarios and not a.rig) or a.runs < 1:
        ap.print_usage(sys.stderr)
        return 2
    if a.logs:
        print_rows([summary(log) for log in a.logs])
        return 0
    rows = []
    with tempfile.TemporaryDirectory() as folder:
        for scenario in a.scenarios:
            for k in range(a.runs):
                log = os.path.join(folder, f"{os.path.splitext(os.path.basename(scenario))[0]}_{k + 1}.h5")
                subprocess.run([a.rig, scenario, "-o", log], check=True, stdout=subprocess.DEVNULL)
                rows.append(summary(log))
    print_rows(rows)
    return 0


if __name__ == "__main__":
    sys.exit(main())
