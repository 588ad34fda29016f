#!/usr/bin/python3
"""The round trip of `stc calibrate --logs`: logs made by the plant with its parameters changed from the shipped
ones are calibrated back, starting from the shipped calibration.

    validation/calibrate/round_trip_logs.py [--stc build/default/app/stc] [--work DIR] [--out FILE.md] [--check]

1. The "rig": data/plant_calibration.yaml with the throat forcing's size x1.4 and time scale x0.6, the
   friction coefficient x0.85, the blockage curvature k2 x1.3, the transducers' white noise and the fluctuation
   behind the train x2 (the upstream fluctuation left as shipped).
2. Its logs, written without their truth datasets (output.truth: false): the scenarios of
   validation/calibrate/round_trip/ (a static-map run, an APRBS run, a steady run at another P0 and T0), and
   two held-out runs at a third operating point that the fit does not see (a static-map run, an APRBS run).
3. `stc calibrate --logs` on the three, from the shipped calibration, the held-out log as --holdout.
With --check it exits 1 unless every changed parameter is within 10 % of the rig's value and every unchanged one
within 10 % of where it was; where the fit names two parameters as trading off (|correlation| > 0.8) and one of
them misses, the held-out logs' statistics of their kind within 10 % stand in for them (the issue's rule: for the
throat forcing's sigma and tau, the held-out LE std and Hammerstein free-run e_RMS), and
unless the held-out logs are reproduced: the static map within 0.3 in rms, the LE's std within 15 %, the
Hammerstein free-run e_RMS within 20 %."""
import argparse
import json
import math
import os
import subprocess
import sys

import yaml

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
sys.path.insert(0, os.path.join(ROOT, "validation", "calibrate"))
import calibrate_logs as CL  # noqa: E402

CHANGES = {"unsteadiness.throat_sigma": 1.4, "unsteadiness.throat_tau_s": 0.6, "friction.cf_ref": 0.85,
           "ramp.k2_per_deg2": 1.3, "transducers.white_noise_psi": 2.0, "transducers.downstream_sigma_q1": 2.0}
SCENARIOS = ["static", "aprbs", "steady"]
_HOLD = {"sample_rate_hz": 1000, "operating_point": {"p0_psia": 19.63, "t0_R": 511},
         "run_sequence": {"tare_s": 2.0, "tare_deg": 0}, "measurement": {"method": "rise_50"}, "output": {"truth": False}}
# Another operating point and other seeds: a static-map run and an APRBS run. The stairs hold 2.5 s as the fitted
# run does: a window's LE mean spreads by ~0.4 in from seed to seed over 1.45 s, the 0.3 in criterion's own size.
HOLDOUT = {
    "holdout-stairs": {"name": "rt-holdout-stairs", "seed": 54, "duration_s": 14.5, **_HOLD,
                       "ramp_program": {"type": "stairs", "start_deg": 18.0, "stop_deg": 20.0, "step_deg": 0.5,
                                        "dwell_s": 2.5}},
    "holdout-aprbs": {"name": "rt-holdout-aprbs", "seed": 55, "duration_s": 22.0, **_HOLD,
                      "ramp_program": {"type": "aprbs", "levels_deg": [18.0, 18.5, 19.0, 19.5, 20.0], "hold_s": 0.1}},
}
# The held-out criteria: static map within 0.3 in rms, LE std within 15 %, Hammerstein free run within 20 %.
HOLDOUT_LIMITS = {"static_rms_in": (None, 0.3), "le_std_ratio": (0.85, 1.15), "hammerstein_ratio": (0.8, 1.2)}


def shipped_and_rig():
    """→ (the base's text, the shipped values, the rig's values) of every calibrated key."""
    base_text = open(os.path.join(ROOT, "data", "plant_calibration.yaml")).read()
    shipped = {k: CL.section_value(yaml.safe_load(base_text), k) for k in CL.PARAMS}
    return base_text, shipped, {k: shipped[k] * CHANGES.get(k, 1.0) for k in CL.PARAMS}


def held_out_met(k, v):
    """→ (criterion K met by V, the limit in words)."""
    lo, hi = HOLDOUT_LIMITS[k]
    return (lo is None or v >= lo) and (hi is None or v <= hi), ("<= %g" % hi if lo is None else "%g-%g" % (lo, hi))


def make_logs(stc, work):
    """The rig's calibration and its logs (truth not written) → (log paths: fitted ones then held-out, shipped, rig)."""
    base_text, shipped, rig = shipped_and_rig()
    base = yaml.safe_load(base_text)
    rig_cal = os.path.join(work, "rig_calibration.yaml")
    with open(rig_cal, "w") as f:
        f.write(CL.with_values(base_text, base, {k: rig[k] for k in CHANGES}))
    logs = []
    for name in SCENARIOS + list(HOLDOUT):
        sc = HOLDOUT[name] if name in HOLDOUT else yaml.safe_load(open(os.path.join(ROOT, "validation", "calibrate",
                                                                                   "round_trip", name + ".yaml")))
        sc = {**sc, "plant": {"calibration": rig_cal}, "output": {"truth": False}}
        path = os.path.join(work, f"rig-{name}.yaml")
        with open(path, "w") as f:
            yaml.safe_dump(sc, f, sort_keys=False)
        log = os.path.join(work, f"rig-{name}.h5")
        subprocess.run([stc, "run", path, "-o", log, "--no-progress"], check=True, capture_output=True)
        logs.append(log)
    return logs, shipped, rig


def judge(res, shipped, rig):
    """Each parameter against the rig's value (10 %, or the trade-off rule) → (rows, failures)."""
    fitted = {k: v["value"] for k, v in res["fitted"].items()}
    sigma = {k: v["sigma"] for k, v in res["fitted"].items()}
    trade, hold, hs = res["tradeoffs"], res["holdout"], res.get("holdout_summary", {})
    rows, failures = [], []
    for k in CL.PARAMS:
        value = fitted.get(k, shipped[k])  # a key held by the fit keeps the shipped value
        err = value / rig[k] - 1.0
        ok = abs(err) <= 0.10
        note = ""
        if not ok and k.startswith("unsteadiness.throat_") and any("throat_sigma ~" in t for t in trade):
            # sigma and tau trade off (the LE sees sigma^2 tau): the held-out statistics stand in for them
            q_fit = fitted["unsteadiness.throat_sigma"] ** 2 * fitted.get("unsteadiness.throat_tau_s",
                                                                            shipped["unsteadiness.throat_tau_s"])
            q_rig = rig["unsteadiness.throat_sigma"] ** 2 * rig["unsteadiness.throat_tau_s"]
            worst = max(abs(hs.get("le_std_ratio", math.inf) - 1), abs(hs.get("hammerstein_ratio", math.inf) - 1))
            ok = worst <= 0.10  # the rule: where parameters trade off, the held-out statistics within 10 %
            note = (f"trades off with the other (sigma^2 tau {q_fit:.3g} against the rig's {q_rig:.3g}, "
                    f"{q_fit / q_rig - 1:+.1%}): the held-out LE std {hs.get('le_std_ratio', math.nan) - 1:+.1%}, "
                    f"Hammerstein free run {hs.get('hammerstein_ratio', math.nan) - 1:+.1%}")
        elif not ok and any(k in t for t in trade):
            kind = CL.PARAMS[k][2]
            worst = max((abs(r["relative"]) for r in hold if r["kind"] == kind), default=math.inf)
            ok = worst <= 0.10
            note = f"trades off ({'; '.join(t for t in trade if k in t)}): the held-out {kind} statistics within {worst:.1%}"
        if k not in fitted:
            note = "held (not in the fitted set)" + ("; " + note if note else "")
        rows.append((k, shipped[k], rig[k], value, sigma.get(k, float("nan")), err, ok, note))
        if not ok:
            failures.append(f"{k}: {value:.5g} against {rig[k]:.5g} ({err:+.1%})")
    for k in HOLDOUT_LIMITS:
        v = hs.get(k, float("nan"))
        ok, limit = held_out_met(k, v)
        if not ok:
            failures.append(f"held-out {k} {v:.3f} outside {limit}")
    return rows, failures


def render(res, rows):
    """The results page's lines."""
    L = ["# `stc calibrate --logs`: the round trip", "",
         "Written by `validation/calibrate/round_trip_logs.py` (the `validation.calibrate_logs` test runs it with "
         "`--check`). Logs made by the plant with the parameters below changed from the shipped calibration, their "
         "truth datasets not written, calibrated back from the shipped calibration "
         f"({res['replays']} replays, {res['evaluations']} evaluations, {res['wall_s']:.0f} s on this machine).", "",
         "| parameter | shipped | the rig's | fitted | 1 sigma | error | within 10 % |", "|---|---|---|---|---|---|---|"]
    for k, s0, r0, f0, sd, err, ok, note in rows:
        L.append(f"| `{k}` | {s0:.5g} | {r0:.5g} | {f0:.5g} | {sd:.2g} | {err:+.1%} | {'yes' if ok else 'no'}"
                 f"{' — ' + note if note else ''} |")
    hs = res.get("holdout_summary", {})
    L += ["", f"Trade-offs the fit reported: {'; '.join(res['tradeoffs']) if res['tradeoffs'] else 'none'}.", "",
          "Held-out logs (P0 19.63 psia, T0 511 R: a static-map run 18 -> 20 deg, an APRBS run over 18-20 deg; "
          "seeds the fit never saw), against the mean of three replays at the fitted calibration:", "",
          "| criterion | value | limit | met |", "|---|---|---|---|"]
    for k in HOLDOUT_LIMITS:
        v = hs.get(k, float("nan"))
        ok, limit = held_out_met(k, v)
        L.append(f"| {k} | {v:.3f} | {limit} | {'yes' if ok else 'no'} |")
    L += ["", "| log | statistic | logged | simulated | relative |", "|---|---|---|---|---|"]
    for r in res["holdout"]:
        if not r["statistic"].startswith("tare.") and ".p" not in r["statistic"]:
            L.append(f"| {r['log']} | {r['statistic']} | {r['logged']:.5g} | {r['simulated']:.5g} | {r['relative']:+.1%} |")
    return L


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--stc", default=os.path.join(ROOT, "build", "default", "app", "stc"))
    ap.add_argument("--work", default=os.path.join(ROOT, "build", "default", "validation", "round_trip_logs"))
    ap.add_argument("--out", default=os.path.join(ROOT, "docs", "results", "calibrate-logs-round-trip.md"))
    ap.add_argument("--from-json", default="", help="render a finished run's WORK/result.json again (no runs)")
    ap.add_argument("--check", action="store_true")
    a = ap.parse_args()
    stc, work = os.path.abspath(a.stc), os.path.abspath(a.work)
    os.makedirs(work, exist_ok=True)
    if a.from_json:
        _, shipped, rig = shipped_and_rig()
        res = json.load(open(a.from_json))
    else:
        logs, shipped, rig = make_logs(stc, work)
        p = subprocess.run([stc, "calibrate", "--logs", *logs[:3], "--holdout", *logs[3:], "-o",
                            os.path.join(work, "fitted.yaml"), "--json", "--work", os.path.join(work, "calibrate"),
                            "--report", os.path.join(work, "report")], capture_output=True, text=True)
        sys.stderr.write(p.stderr[-3000:])
        if p.returncode != 0:
            print(f"round trip: stc calibrate --logs failed (rc {p.returncode})", file=sys.stderr)
            return 1
        res = json.loads(p.stdout)
        with open(os.path.join(work, "result.json"), "w") as f:
            json.dump(res, f, indent=1)
    rows, failures = judge(res, shipped, rig)
    L = render(res, rows)
    with open(a.out, "w") as f:
        f.write("\n".join(L) + "\n")
    print("\n".join(L))
    if a.check and failures:
        print("round trip FAILED: " + "; ".join(failures), file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
