#!/usr/bin/python3
"""`stc calibrate --logs` replays a varying P0 as it was logged: a log made with a P0 decrease (22.85 -> 19.5 psia
over 2 s, Fig 6.17's kind) gets a replay whose P0 reading follows the log's to within 0.02 psi in every 50 ms
window, each run's channel offset taken out: the windows' own noise is about 2 mpsi (the P0 channel's 0.005 psi
white noise, both runs), and the knots' smoothsteps depart from the log's curve by at most 0.1 of a knot's change
(8 mpsi on this ramp). Without the inverse of the chamber's 65 ms lag the replay trails the log by 0.13-0.16 psi
mid-ramp; at the mean P0 it would miss by up to 1.7 psi. A log whose P0 holds is replayed at its mean.
    validation/calibrate/test_p0_replay.py STC [WORK]"""
import os
import subprocess
import sys
import tempfile

import numpy as np
import yaml

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
sys.path.insert(0, HERE)
import calibrate_logs as CL  # noqa: E402

SCENARIO = """name: p0-replay
seed: 5
duration_s: 8.0
sample_rate_hz: 1000
operating_point: {p0_psia: 22.85, t0_R: 515}
run_sequence: {tare_s: 1.0, tare_deg: 0}
ramp_program: {type: steps, steps: [[0, 17.5]]}
output: {truth: false}
"""
PROFILE = "disturbances:\n  p0_profile: [[0, 22.85], [3.0, 22.85], [5.0, 19.5]]\n"


def run(stc, text, path):
    with open(path + ".yaml", "w") as f:
        f.write(text)
    subprocess.run([stc, "run", path + ".yaml", "-o", path, "--no-progress"], check=True, stdout=subprocess.DEVNULL)
    return CL.read_log(path)


def window_means(p0, n=50):
    m = len(p0) // n
    return p0[:m * n].reshape(m, n).mean(axis=1)


def main():
    stc = os.path.abspath(sys.argv[1])
    work = sys.argv[2] if len(sys.argv) > 2 else tempfile.mkdtemp(prefix="p0-replay-")
    os.makedirs(work, exist_ok=True)
    steady = run(stc, SCENARIO, os.path.join(work, "steady.h5"))
    assert CL.p0_profile(steady, lambda: 0.065) is None, "a P0 that holds must be replayed at its mean"
    log = run(stc, SCENARIO + PROFILE, os.path.join(work, "falling.h5"))
    profile = CL.p0_profile(log, lambda: 0.065)
    assert profile is not None and len(profile) == 160, (profile and len(profile))
    rep = CL.Replayer(stc, os.path.join(work, "replay"), 1, os.path.join(ROOT, "data", "plant_calibration.yaml"))
    lag = rep.chamber_lag_s(515.0)
    assert 0.055 < lag < 0.075, lag  # V0 / (gamma A* Gamma sqrt(R T0)): 0.05 m^3 over a Mach 1.8 nozzle, 65 ms
    cal, _ = rep.candidate({})
    sc = rep.scenario(log, cal, CL.FIT_SEED, False)
    assert sc["disturbances"]["p0_profile"] == CL.p0_profile(log, lambda: lag), "the replay must take the logged P0"
    replay = run(stc, yaml.safe_dump(sc, sort_keys=False), os.path.join(work, "replay.h5"))
    a, b = window_means(log["p0"]), window_means(replay["p0"])
    # Each run's P0 channel has its own calibration error (a few tenths of a percent): compare the changes from
    # each run's own first second.
    worst = float(np.max(np.abs((a - a[:20].mean()) - (b - b[:20].mean()))))
    at_mean = float(np.max(np.abs(a - np.mean(log["p0"]))))
    print(f"P0 of the replay against the log, 50 ms windows: worst {worst:.4f} psi (at the mean P0: {at_mean:.2f})")
    assert worst < 0.02, worst
    assert at_mean > 1.0, at_mean  # the test has a P0 that a replay at the mean would miss
    return 0


if __name__ == "__main__":
    sys.exit(main())
