#!/usr/bin/python3
"""Calibrates the plant from a rig's own run logs (`stc calibrate --logs`, docs/cli/calibrate.md):

    /usr/bin/python3 validation/calibrate/calibrate_logs.py --logs RUN.h5 [RUN.h5 ...] -o CALIBRATION.yaml
        [--params KEY[:LO:HI],...] [--holdout RUN.h5 ...] [--base CAL.yaml] [--report DIR] [--json]
        [--stc PATH] [--work DIR] [--max-evals N] [--jobs N]

What a log is read for (never its truth datasets: `truth/*`, `actuator/phi_deg` are not opened):
`sample/p_psia` (the volts through the rig file's calibration, as logged), `sample/p0_psia`, `sample/t0_R`,
`actuator/phi_cmd_deg`, `control/x_meas_in` (the LE estimate of the scenario's measurement method), the
`scenario` attribute (its run sequence and measurement) and, where the log has one, the optical LE track
(`optical/time_s`, `optical/x_le_in`: a shadowgraph's frames, NaN where a frame shows no LE; the replays then
give the plant's LE at the same frame rate). Each log is cut into what it can inform:
  - the tare (the first `run_sequence.tare_s`, ramp at tare_deg): the stations' p/P0 (the Fanno profile:
    friction.cf_ref), their fluctuation (transducers.upstream_sigma_q) and P0's sample-to-sample noise
    (transducers.white_noise_psi: the P0 channel carries the white noise and no flow fluctuation);
  - held commands (>= 0.5 s): the stations' pressure ratios to their tare and the LE's mean (the static map:
    ramp.k2_per_deg2, friction.cf_ref); held >= 1 s also the LE's std and its median range in 51 ms (the
    unsteadiness: unsteadiness.throat_sigma, unsteadiness.throat_tau_s);
  - a programme of >= 20 command changes (APRBS): the LE's mean, std and 10 ms increments (both);
  - held commands, the stations wholly behind the train: their sample-to-sample fluctuation
    (transducers.downstream_sigma_q1).
The LE's statistics count only where the pressures show the train in the array (in_view) and the estimator
placed it in the duct: a held command where that holds for >= 80 % of its samples, the programme's samples where
it holds.
A parameter that no given log informs keeps its prior (the base's) value and is named so.

The plant is run on each log's own inputs: its scenario with the ramp programme replaced by the logged
command (as steps), open loop, at the log's P0 (as logged where it varies, else its mean) and mean T0, with
the candidate calibration and a fixed seed. Each statistic s_j is matched, not the time series:
r_j = (sim_j - log_j) / (sqrt(2) n_j), n_j its seed-to-seed spread (five seeds at the start values, with floors:
seed_noise), so that r_j ~ N(0, 1) at the truth. The fit goes by stages that follow what informs what (tare -> the transducer noise; tare and static ->
cf_ref; static -> k2; unsteadiness -> sigma and tau), pass after pass until the values settle (run_fit); each
a bounded Nelder-Mead (one parameter: Brent's bounded search) on the parameters scaled to [0, 1] (the
statistics are deterministic at fixed seeds but not smooth: an edge frame or a crossing makes them jump).
Uncertainties: the Jacobian of r at the fit by central differences, covariance (J^T J)^-1; parameters that
trade off show as a large correlation and are named. Every replay is cached in WORK (keyed by the candidate
calibration's text, the log, the seed and this file's code): a rerun resumes. Progress goes to stderr; --json
prints a summary."""
import argparse
import concurrent.futures as cf
import hashlib
import json
import math
import os
import re
import subprocess
import sys
import threading
import time

import h5py
import numpy as np
import yaml

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
sys.path.insert(0, os.path.join(ROOT, "validation", "calibrate"))
import calibrate as CAL  # noqa: E402  (the calibration text helpers: with_sections, git_revision)

# key: (lo, hi, what informs it, prior when the base file is silent)
PARAMS = {
    "friction.cf_ref": (0.0015, 0.0035, "tare", None),
    "transducers.upstream_sigma_q": (0.0005, 0.02, "tare", 0.004),
    "transducers.white_noise_psi": (0.0005, 0.05, "tare", 0.005),
    "transducers.downstream_sigma_q1": (0.002, 0.1, "downstream", 0.02),
    "ramp.k2_per_deg2": (0.0, 0.0008, "static", None),
    "unsteadiness.throat_sigma": (0.0005, 0.012, "unsteady", 0.0),
    "unsteadiness.throat_tau_s": (0.0012, 0.03, "unsteady", 0.01),
}
# The throat forcing's time scale is not in the default set: with tau well below the LE's own time constant
# (1.5-6 ms against 40-60 ms) every LE statistic sees the forcing's low-frequency level sigma^2 tau, so logs fix
# that product and not the split (measured: docs/results/calibrate-logs-round-trip.md). Name it in --params to
# fit it anyway; the fit then reports the trade-off.
DEFAULT_PARAMS = ",".join(k for k in PARAMS if k != "unsteadiness.throat_tau_s")
# The stages: (label, the parameters, the families of statistics they are fitted on). Friction has a stage of its
# own on the tare and the held commands together: the held ratios pin it about 10x more sharply than the tare's p/P0
# (ten library logs, C_f -2 %: the static cost 961 -> 3592, the tare's 216 -> 188, its own minimum there), so fitted
# on the tare alone it lands where the tare's small biases put it (-2 %) and k2 then compensates (+15 %).
STAGES = [("tare", ["transducers.upstream_sigma_q", "transducers.white_noise_psi"], ["tare"]),
          ("friction", ["friction.cf_ref"], ["tare", "static"]),
          ("static", ["ramp.k2_per_deg2"], ["static"]),
          ("downstream", ["transducers.downstream_sigma_q1"], ["downstream"]),
          ("unsteady", ["unsteadiness.throat_sigma", "unsteadiness.throat_tau_s"], ["unsteady"])]
REQUIRED = ["time_s", "sample/p_psia", "sample/p0_psia", "sample/t0_R", "actuator/phi_cmd_deg", "control/x_meas_in"]
NOISE_SEEDS = (9101, 9102, 9103, 9104, 9105)
FIT_SEED = 9101
HELD_MIN_S, SETTLE_S, LONG_HELD_S, APRBS_CHANGES = 0.5, 0.3, 1.0, 20
# A log's P0 is replayed as it was logged (knots of P0_KNOT_S means: the P0 channel's white noise, 0.005-0.01 psi,
# averages to about 1 mpsi) when the knots span more than P0_VARIES of its mean (0.1 psi at 20 psia: 70 times the
# knots' own noise); a P0 that holds is replayed at its mean. The logged P0 is the stagnation chamber's, which lags
# the regulator's set point (a first-order lag of the chamber's volume, about 65 ms): the replay's set point is the
# logged P0 plus that lag times its slope, so that the plant's chamber follows the log.
P0_KNOT_S, P0_VARIES = 0.05, 0.005


usage = CAL.usage  # a bad argument or an unusable log: one line on stderr, exit 2, nothing run


class LogError(Exception):
    pass


def text_attr(f, key, default=""):
    v = f.attrs.get(key, default)
    return v.decode() if isinstance(v, bytes) else str(v)


def read_log(path, hashed=True):
    """The parts of a run log the calibration uses, or LogError saying what is missing and who wrote it; HASHED:
    with the file's hash (the replay cache's key; a replay's own log needs none)."""
    try:
        f = h5py.File(path, "r")
    except OSError:
        try:
            f = h5py.File(path, "r", libver="latest", swmr=True)  # a killed run's log keeps its write mark
        except OSError as e:
            raise LogError(f"{path}: not a readable HDF5 run log ({e})") from None
    with f:
        who = f"written by stc {text_attr(f, 'stc_version', '(no version)')} (revision {text_attr(f, 'git_revision', '?')})"
        missing = [d for d in REQUIRED if d not in f] + (["the scenario attribute"] if "scenario" not in f.attrs else [])
        if missing:
            layout = " (the plant-run layout of `stc plant run` before it wrote run logs)" if "ramp_program" in f.attrs else ""
            raise LogError(f"{path}: {who}{layout} lacks {', '.join(missing)}: a calibration needs a run log of "
                           f"`stc run` or `stc-rig` (docs/formats/run-log.md)")
        log = {"path": os.path.abspath(path), "who": who,
               "rate": float(f.attrs["sample_rate_hz"]), "scenario": yaml.safe_load(text_attr(f, "scenario")),
               "t": f["time_s"][:], "p": f["sample/p_psia"][:], "p0": f["sample/p0_psia"][:],
               "t0": f["sample/t0_R"][:], "cmd": f["actuator/phi_cmd_deg"][:], "x": f["control/x_meas_in"][:]}
        if "optical/time_s" in f and "optical/x_le_in" in f:
            log["optical"] = (f["optical/time_s"][:], f["optical/x_le_in"][:])
    n = min(len(log[k]) for k in ("t", "p", "p0", "t0", "cmd", "x"))
    if n < 10:
        raise LogError(f"{path}: {who} holds {n} samples")
    for k in ("t", "p", "p0", "t0", "cmd", "x"):
        log[k] = log[k][:n]
    if hashed:
        with open(path, "rb") as fh:
            log["hash"] = hashlib.sha1(fh.read()).hexdigest()[:16]
    return log


def p0_profile(log, lag_s):
    """The regulator's set point that makes the plant's chamber follow the logged P0, as disturbances.p0_profile
    points [[t_s, psia], ...]: P0_KNOT_S means from the tare on, each at its window's middle, plus the chamber's
    lag (LAG_S(), called only then) times their slope; None when the means span no more than P0_VARIES of their
    mean (P0 holds)."""
    fs, p0 = log["rate"], log["p0"]
    seq = (log["scenario"] or {}).get("run_sequence") or {}
    i0 = int(round((float(seq.get("ambient_s", 0.0)) + float(seq.get("vacuum_s", 0.0))) * fs))
    n = max(1, int(round(P0_KNOT_S * fs)))
    m = (len(p0) - i0) // n
    if m < 3:
        return None
    means = p0[i0:i0 + m * n].reshape(m, n).mean(axis=1)
    if means.max() - means.min() <= P0_VARIES * means.mean():
        return None
    t = (i0 + n * (np.arange(m) + 0.5)) / fs
    p_set = means + lag_s() * np.gradient(means, t)
    return [[round(float(a), 6), round(float(b), 4)] for a, b in zip(t, p_set)]


def command_changes(c):
    """The indices where the command C takes a new value."""
    return (np.flatnonzero(np.diff(c)) + 1).tolist()


def segments(log):
    """The log cut into the tare, held commands and a programme: {tare: (i0, i1) | None, held: [(i0, i1)],
    aprbs: (i0, i1) | None} in sample indices (windows already past their settling)."""
    fs, cmd = log["rate"], log["cmd"]
    seq = (log["scenario"] or {}).get("run_sequence") or {}
    pre = float(seq.get("ambient_s", 0.0)) + float(seq.get("vacuum_s", 0.0))
    tare_s = float(seq.get("tare_s", 0.0))
    i_pre, i_deploy = int(round(pre * fs)), int(round((pre + tare_s) * fs))
    out = {"tare": None, "held": [], "aprbs": None, "deploy": i_deploy}
    if tare_s >= 0.4:
        out["tare"] = (i_pre + int(0.5 * tare_s * fs), i_deploy)  # its second half: the flow settled
    c = cmd[i_deploy:]
    edges = [0] + command_changes(c) + [len(c)]
    for a, b in zip(edges[:-1], edges[1:]):
        if (b - a) / fs >= HELD_MIN_S:
            out["held"].append((i_deploy + a + int(SETTLE_S * fs), i_deploy + b))
    if len(edges) - 2 >= APRBS_CHANGES:
        out["aprbs"] = (i_deploy + int(SETTLE_S * fs), len(cmd))
    return out


def in_array(x):
    """x_Meas where the estimator placed the LE inside the duct (edge rules give 0 or the far end)."""
    return x[np.isfinite(x) & (x > 0.5) & (x < 23.0)]


# A station behind the train's leading edge reads at least this ratio to its tare (measured on the plant: 1.0 ahead
# of the train, 2.0-2.8 behind it, nothing between), so the LE is in the array when one of stations 1-13 does.
TRAIN_RISE = 1.3


def behind_train(p, p0, ref):
    """[n x 14]: True where a station reads >= TRAIN_RISE x its tare ratio REF (it is behind the train's LE)."""
    return p / (p0[:, None] * ref) >= TRAIN_RISE


def in_view(behind, skip):
    """Per sample: True where the pressures say the train's LE is inside the array (a station of 1-13, not
    SKIPped, is BEHIND it). Beyond the last station the estimator has no crossing to find and, without its edge
    rules, reports noise: those samples inform nothing."""
    live = [i for i in range(13) if i + 1 not in skip]
    return behind[:, live].any(axis=1) if live else np.zeros(len(behind), dtype=bool)


def dead_stations(log):
    """Stations (1-based) the log cannot be trusted on: a NaN, or a reading that does not move (a dead channel or
    a stuck one) over the deployed part. They are left out of every statistic, here and in the replays."""
    p, dep = log["p"], segments(log)["deploy"]
    bad = []
    for i in range(p.shape[1]):
        col = p[:, i]
        if not np.all(np.isfinite(col)) or np.ptp(col[dep:] if len(col) > dep + 10 else col) == 0.0:
            bad.append(i + 1)
    return bad


def statistics(log, exclude=None, want=None):
    """{name: (value, kind, floor)}: what the log says, each with the family that it informs. EXCLUDE: stations
    (1-based) left out (default: the log's dead ones). WANT: for a replay, the names of its log's statistics: the
    windows its log chose (where the log sees the LE) are scored whatever the replay's LE does there."""
    s, seg, fs = {}, segments(log), log["rate"]
    p, p0, x = log["p"], log["p0"], log["x"]
    skip = set(dead_stations(log) if exclude is None else exclude)
    if seg["tare"]:
        a, b = seg["tare"]
        m0 = p0[a:b].mean()
        live = [i for i in range(13) if i + 1 not in skip]
        for i in live:
            s[f"tare.p{i + 1}"] = (p[a:b, i].mean() / m0, "tare", 2e-4)
        if live:
            s["tare.sigma"] = (float(np.mean(p[a:b, live].std(axis=0)) / m0), "tare", 2e-5)
        s["p0.white_psi"] = (float(np.diff(p0[a:b]).std() / math.sqrt(2.0)), "tare", 2e-5)
    # Held stretches: each station's pressure as a ratio to its own tare where the log has one (the rig's pressure
    # ratio: a transducer's gain error cancels, as it does on the rig), else to P0.
    ref = (p[seg["tare"][0]:seg["tare"][1]].mean(axis=0) / p0[seg["tare"][0]:seg["tare"][1]].mean()
           if seg["tare"] else np.ones(14))
    # The train's rise is judged against the tare, or without one against each station's lowest level over the
    # deployed part (5th percentile of p/P0: the station ahead of the train).
    rise_ref = ref if seg["tare"] else np.percentile(p[seg["deploy"]:] / p0[seg["deploy"]:, None], 5, axis=0)
    # Only where the log sees the LE inside the array (the pressures say the train is there, and the estimator
    # placed it in the duct): a train beyond the last station, near the hinge or not formed makes every statistic
    # a switch (formation, swallowing) or the estimator's noise, which a fit of the map's shape must not chase.
    for k, (a, b) in enumerate(seg["held"]):
        mask = behind_train(p[a:b], p0[a:b], rise_ref)
        seen = in_view(mask, skip)
        xs = in_array(x[a:b][seen])
        if (len(xs) >= 0.8 * (b - a)) if want is None else (f"held{k}.x_mean" in want and len(xs) >= 2):
            m0 = p0[a:b].mean()
            # A station that the LE crosses during the window is a switch (its mean says how long the LE spent
            # upstream of it, which x_mean says better): only stations wholly ahead of or behind the train count.
            behind = mask.mean(axis=0)
            for i in range(14):
                name = f"held{k}.p{i + 1}"
                if i + 1 not in skip and ((behind[i] in (0.0, 1.0)) if want is None else name in want):
                    s[name] = (p[a:b, i].mean() / m0 / ref[i], "static", 2e-3)
            # Behind the train the wall sees the subsonic flow's fluctuation (transducers.downstream_sigma_q1): its
            # sample-to-sample part, over the stations wholly behind but the first of them (the LE's slow wander,
            # 40-60 ms, hardly moves a 1 ms difference, but at the foot of the train the stations' fast position
            # jitter on the steep rise does; the white noise, a few % of it, is the tare's).
            live = [i for i in range(14) if i + 1 not in skip]
            back = [i for i in live if behind[i] == 1.0][1:]
            if not back and want is not None:  # a replay whose LE sits further back than its log's: what it has
                back = [i for i in live if behind[i] == 1.0] or [i for i in live if behind[i] > 0.5]
            name = f"held{k}.behind_sd"
            if back and (want is None or name in want):
                d = np.diff(p[a:b, back], axis=0).std(axis=0) / math.sqrt(2.0) / m0
                s[name] = (float(d.mean()), "downstream", 1e-5)
            s[f"held{k}.x_mean"] = (float(xs.mean()), "static", 0.02)
            if (b - a) / fs >= LONG_HELD_S:
                s[f"held{k}.x_std"] = (float(xs.std()), "unsteady", 0.01)
                w = max(2, int(round(0.0512 * fs)))
                xw = np.where(seen, x[a:b], np.nan)[: (b - a) // w * w].reshape(-1, w)
                ok = np.all(np.isfinite(xw), axis=1)
                if ok.sum() >= 5:
                    s[f"held{k}.x_range51"] = (float(np.median(np.ptp(xw[ok], axis=1))), "unsteady", 0.01)
    if "optical" in log:
        s.update(optical_statistics(log, seg, want))
    if seg["aprbs"]:
        a, b = seg["aprbs"]
        seen = in_view(behind_train(p[a:b], p0[a:b], rise_ref), skip)
        xs = in_array(x[a:b][seen])
        if (len(xs) >= 0.8 * (b - a)) if want is None else ("aprbs.x_mean" in want and len(xs) >= 2):
            s["aprbs.x_mean"] = (float(xs.mean()), "static", 0.02)
            s["aprbs.x_std"] = (float(xs.std()), "unsteady", 0.01)
            lag = max(1, int(round(0.01 * fs)))
            xv = np.where(seen, x[a:b], np.nan)
            s["aprbs.dx10_std"] = (float(np.nanstd(xv[lag:] - xv[:-lag])), "unsteady", 0.005)
    return s


def optical_statistics(log, seg, want=None):
    """The optical LE's (a shadowgraph track: `optical/time_s`, `optical/x_le_in`, NaN where a frame shows no LE)
    statistics: per held command its mean (static) and, held >= 1 s, its std (unsteady); over an APRBS programme
    its mean, std and the std of its 10 ms increments. A window counts where >= 80 % of its frames show the LE:
    the camera sees it where the array does not (beyond the last station), without the estimator's error. WANT:
    as statistics()."""
    t_f, x_f = log["optical"]
    t, fs, s = log["t"], log["rate"], {}

    def chosen(xo, name, least):
        n = int(np.isfinite(xo).sum())
        return (len(xo) >= least and n >= 0.8 * len(xo)) if want is None else (name in want and n >= 2)

    def frames(a, b):
        i0, i1 = np.searchsorted(t_f, [t[a] - 0.5 / fs, t[b - 1] + 0.5 / fs])
        return x_f[i0:i1]
    for k, (a, b) in enumerate(seg["held"]):
        xo = frames(a, b)
        if chosen(xo, f"held{k}.xo_mean", 5):
            s[f"held{k}.xo_mean"] = (float(np.nanmean(xo)), "static", 0.02)
            if (b - a) / fs >= LONG_HELD_S:
                s[f"held{k}.xo_std"] = (float(np.nanstd(xo)), "unsteady", 0.01)
    if seg["aprbs"]:
        a, b = seg["aprbs"]
        xo = frames(a, b)
        if chosen(xo, "aprbs.xo_mean", 20):
            s["aprbs.xo_mean"] = (float(np.nanmean(xo)), "static", 0.02)
            s["aprbs.xo_std"] = (float(np.nanstd(xo)), "unsteady", 0.01)
            lag = max(1, int(round(0.01 * frame_rate(log["optical"]))))
            s["aprbs.dxo10_std"] = (float(np.nanstd(xo[lag:] - xo[:-lag])), "unsteady", 0.005)
    return s


def shadowgraph(rep_path, frame_rate_hz):
    """A replay's optical track as the rig's camera would have had it: the plant's LE at the frame instants
    (every sample_rate / frame_rate-th sample, as sim/plant/shadowgraph.hpp), NaN with no train formed."""
    with h5py.File(rep_path, "r") as f:
        t, x, formed = f["time_s"][:], f["truth/x_le_in"][:], f["truth/formed"][:]
        fs = float(f.attrs["sample_rate_hz"])
    step = max(1, int(round(fs / frame_rate_hz)))
    k = np.arange(step - 1, len(t), step)
    return t[k], np.where(formed[k] > 0, x[k], np.nan)


def frame_rate(optical):
    """An optical track's frames per second (500 when it is too short to tell)."""
    t_f = optical[0]
    return float((len(t_f) - 1) / (t_f[-1] - t_f[0])) if len(t_f) > 1 and t_f[-1] > t_f[0] else 500.0


def hammerstein_e_rms(stc, path, log):
    """Table 5.10's check on a log with an APRBS programme: the phi_meas -> x_Meas Hammerstein model (cubic map,
    ARX(2, 2), nk 1; `stc identify`) fitted on the programme, its free-run e_RMS there, in; NaN without one.
    The map and the ARX in one least squares (--static-method regress): over an APRBS of 2 deg (what keeps the LE
    in the array on a steep map) the two-stage method's rank-1 step is ill-conditioned, and one seed in four gave a
    cubic of coefficients 6179, -976, 51.5, -0.906 and a free run of 1.83 in against 0.86-0.98 for the others;
    regress gave 1.11-1.24 over the same four."""
    seg = segments(log)
    if not seg["aprbs"]:
        return float("nan")
    t0 = seg["aprbs"][0] / log["rate"]
    model = f"{path}.{os.getpid()}.{threading.get_ident()}.model.yaml"
    p = subprocess.run([stc, "identify", "--data", path, "--input", "phi_meas", "--output", "x_meas", "--na", "2",
                        "--nb", "2", "--nk", "1", "--static-method", "regress", "--t-start-s", f"{t0:.3f}", "-o", model,
                        "--json"],
                       capture_output=True, text=True)
    if os.path.exists(model):
        os.unlink(model)
    if p.returncode != 0:
        return float("nan")
    return float(json.loads(p.stdout).get("simulation_e_rms", float("nan")))


def kinds_of(stats):
    return sorted({v[1] for v in stats.values()})


# ---------------------------------------------------------------------------------------------------------
# candidates and replays

def section_value(base, key):
    sec, name = key.split(".")
    v = (base.get(sec) or {}).get(name)
    if v is None:
        v = PARAMS[key][3]
    if v is None:
        raise KeyError(f"the base calibration has no {key}")
    return float(v)


def with_values(text, base, values):
    """The base calibration's text with VALUES {key: value} set: scalars in place, the unsteadiness and
    transducers sections rewritten whole (calibrate.with_sections keeps the rest and its comments)."""
    sections = {}
    for sec in ("unsteadiness", "transducers"):
        keys = {k: v for k, v in values.items() if k.startswith(sec + ".")}
        if not keys:
            continue
        cur = dict(base.get(sec) or {})
        if sec == "unsteadiness":
            cur = {**CAL.UNSTEADY_DEFAULT, **cur}
        cur.update({k.split(".")[1]: v for k, v in keys.items()})
        sections[sec] = sec + ":\n" + "".join(f"  {k}: {float(v):.6g}\n" for k, v in cur.items())
    for key, v in values.items():
        sec, name = key.split(".")
        if sec in ("unsteadiness", "transducers"):
            continue
        pat = re.compile(rf"(^{sec}:\n(?:[ #].*\n)*?  {name}: )([^\n#]*)", re.M)
        if not pat.search(text):
            raise KeyError(f"the base calibration has no {key} to set")
        text = pat.sub(lambda m: m.group(1) + f"{float(v):.6g}", text, count=1)
    return CAL.with_sections(text, sections, drop=("fidelity_residuals", "log_fit"))


class Replayer:
    """Runs the plant on a log's inputs with a candidate calibration; caches the statistics."""

    def __init__(self, stc, work, jobs, base_path):
        self.stc, self.work, self.jobs = stc, work, jobs
        self.base_text = open(base_path).read()
        self.base = yaml.safe_load(self.base_text)
        os.makedirs(os.path.join(work, "candidates"), exist_ok=True)
        os.makedirs(os.path.join(work, "replays"), exist_ok=True)
        self.cache_path = os.path.join(work, "replays.json")
        self.cache = json.load(open(self.cache_path)) if os.path.exists(self.cache_path) else {}
        st = os.stat(stc)
        with open(os.path.abspath(__file__), "rb") as me:  # the statistics' definitions are part of the key
            code = hashlib.sha1(me.read()).hexdigest()[:8]
        self.stc_id = f"{st.st_size}:{st.st_mtime_ns}:{code}"
        self.runs = 0
        self.lag_lock = threading.Lock()

    def candidate(self, values):
        text = with_values(self.base_text, self.base, values)
        tag = hashlib.sha1(text.encode()).hexdigest()[:12]
        path = os.path.join(self.work, "candidates", f"cal-{tag}.yaml")
        if not os.path.exists(path):
            part = f"{path}.{os.getpid()}.part"
            with open(part, "w") as f:
                f.write(text)
            os.replace(part, path)
        return path, tag

    def scenario(self, log, cal_path, seed, tare_only):
        sc = dict(log["scenario"] or {})
        for k in ("controller", "x_des", "noise", "output", "loop", "realtime", "samples_per_set", "set_boundary_glitch"):
            sc.pop(k, None)
        seg = segments(log)
        fs, cmd = log["rate"], log["cmd"]
        dep = seg["deploy"]
        c = cmd[dep:]
        steps = [[0.0, float(c[0]) if len(c) else 0.0]] + \
                [[round(k / fs, 9), float(c[k])] for k in command_changes(c)]
        sc["ramp_program"] = {"type": "steps", "steps": steps}
        sc["operating_point"] = {"p0_psia": round(float(np.mean(log["p0"])), 4), "t0_R": round(float(np.mean(log["t0"])), 3)}
        dist = {k: v for k, v in (sc.get("disturbances") or {}).items() if k != "p0_profile"}
        profile = p0_profile(log, lambda: self.chamber_lag_s(float(np.mean(log["t0"]))))  # the log's, not its scenario's
        if profile:  # the chamber starts where the log's does
            dist["p0_profile"] = profile
            sc["operating_point"]["p0_psia"] = profile[0][1]
        sc.pop("disturbances", None)
        if dist:
            sc["disturbances"] = dist
        sc["name"] = f"replay-{log['hash'][:8]}"
        sc["seed"] = int(seed)
        sc["duration_s"] = (len(cmd) / fs) if not tare_only else min(len(cmd) / fs, (dep + 1) / fs)
        sc["sample_rate_hz"] = fs
        sc["plant"] = {**(sc.get("plant") or {}), "calibration": cal_path, "model": "quasi1d"}
        sc["output"] = {"truth": "optical" in log}  # the plant's LE stands in for the rig's camera
        return sc

    def chamber_lag_s(self, t0_r):
        """The plant's P0 lag at T0: its chamber's 63 % time after a 1 psi step of the regulator's set point (noise
        off; measured once per T0 and code, cached with the replays)."""
        key = f"chamber-lag:{t0_r:.1f}:{self.stc_id}"
        with self.lag_lock:  # the replays' threads share it
            if key not in self.cache:
                self.cache[key] = self.measure_chamber_lag_s(t0_r)
        return self.cache[key]

    def measure_chamber_lag_s(self, t0_r):
        t_step, fs = 0.5, 10000.0
        sc = {"name": "chamber-lag", "seed": 1, "duration_s": 1.1, "sample_rate_hz": fs,
              "operating_point": {"p0_psia": 20.0, "t0_R": round(t0_r, 1)},
              "run_sequence": {"tare_s": 1.0, "tare_deg": 0},
              "ramp_program": {"type": "steps", "steps": [[0, 0]]},
              "disturbances": {"p0_profile": [[0, 20.0], [t_step, 20.0], [t_step + 1e-4, 21.0]]},
              "noise": {"throat_sigma": 0, "transducers": False}, "output": {"truth": False},
              "plant": {"calibration": self.candidate({})[0], "model": "quasi1d"}}
        base = os.path.join(self.work, "replays", f"chamber-lag-{t0_r:.1f}")
        rep = self.run_scenario(sc, base, f"the chamber's lag at T0 {t0_r:.1f} R")
        t, p0 = rep["t"], rep["p0"]
        rise = (p0 - p0[t < t_step].mean()) / (p0[t > 0.95].mean() - p0[t < t_step].mean())
        k = int(np.flatnonzero((t > t_step) & (rise >= 1.0 - math.exp(-1.0)))[0])
        frac = (1.0 - math.exp(-1.0) - rise[k - 1]) / (rise[k] - rise[k - 1])  # between the two samples
        os.unlink(base + ".h5")
        return float(t[k - 1] + frac * (t[k] - t[k - 1]) - t_step)

    def run_scenario(self, sc, base, what):
        """`stc run` of scenario SC (written to BASE.yaml, kept only when the run fails) → its log BASE.h5, read."""
        with open(base + ".yaml", "w") as f:
            yaml.safe_dump(sc, f, sort_keys=False)
        p = subprocess.run([self.stc, "run", base + ".yaml", "-o", base + ".h5", "--no-progress"],
                           capture_output=True, text=True)
        if p.returncode != 0:
            raise RuntimeError(f"{what}: stc run: rc {p.returncode}: {p.stderr.strip()[-300:]}")
        os.unlink(base + ".yaml")
        return read_log(base + ".h5", hashed=False)

    def replay_file(self, log, values, seed, path):
        """One replay kept as a run log at PATH (NAME.h5: the report's time series)."""
        cal_path, _ = self.candidate(values)
        return self.run_scenario(self.scenario(log, cal_path, seed, False), os.path.splitext(path)[0],
                                 f"replay of {log['path']}")

    def stats(self, log, values, seed, tare_only=False, check=False):
        """The replay's statistics; CHECK adds the Hammerstein free-run e_RMS (held-out logs)."""
        cal_path, tag = self.candidate(values)
        key = f"{tag}:{log['hash']}:{seed}:{int(tare_only)}:{int(check)}:{self.stc_id}"
        if key not in self.cache:
            sc = self.scenario(log, cal_path, seed, tare_only)
            base = os.path.join(self.work, "replays", key.replace(":", "-"))
            rep = self.run_scenario(sc, base, f"replay of {log['path']}")
            if "optical" in log:
                rep["optical"] = shadowgraph(base + ".h5", frame_rate(log["optical"]))
            if "chosen" not in log:  # the log's own choices, once per log
                log["dead"] = dead_stations(log)
                log["chosen"] = set(statistics(log))
            st = {k: v[0] for k, v in statistics(rep, exclude=log["dead"], want=log["chosen"]).items()}
            if check:
                st["aprbs.hammerstein_e_rms"] = hammerstein_e_rms(self.stc, base + ".h5", rep)
            os.unlink(base + ".h5")
            self.cache[key] = st
            self.runs += 1
        return self.cache[key]

    def save(self):
        with open(self.cache_path + ".part", "w") as f:
            json.dump(self.cache, f)
        os.replace(self.cache_path + ".part", self.cache_path)

    def all_stats(self, logs, values, seed, tare_only=False, check=False):
        self.candidate(values)  # written once, before the threads read it
        with cf.ThreadPoolExecutor(self.jobs) as ex:
            out = list(ex.map(lambda lg: self.stats(lg, values, seed, tare_only, check), logs))
        self.save()
        return out


# ---------------------------------------------------------------------------------------------------------
# the fit

class Fit:
    def __init__(self, rep, logs, log_stats, params, max_evals):
        self.rep, self.logs, self.log_stats, self.params, self.max_evals = rep, logs, log_stats, params, max_evals
        self.values = {k: section_value(rep.base, k) for k, _, _ in params}
        self.bounds = {k: (lo, hi) for k, lo, hi in params}
        self.evals = 0
        self.noise = self.seed_noise()

    def seed_noise(self):
        """n_j: each statistic's spread over five seeds at the current values, floored by its own floor and by half
        the median spread of its family in its log (the same statistic over the log's windows: `held*.x_mean`,
        `held*.p7`, ...). Five seeds estimate a spread to about +-35 %, and now and then far too small (the lower
        5 % point is 0.4x): the family's floor keeps one such statistic from ruling the cost."""
        runs = [self.rep.all_stats(self.logs, self.values, s) for s in NOISE_SEEDS]
        noise = []
        for li, ls in enumerate(self.log_stats):
            sd = {}
            for name in ls:
                vals = [r[li].get(name, float("nan")) for r in runs]
                sd[name] = float(np.std(vals, ddof=1)) if all(math.isfinite(v) for v in vals) else float("nan")
            family = {}
            for name, v in sd.items():
                if math.isfinite(v):
                    family.setdefault(re.sub(r"^held\d+\.", "held.", name), []).append(v)
            n = {}
            for name, (_, _, floor) in ls.items():
                fam = family.get(re.sub(r"^held\d+\.", "held.", name))
                floor = max(floor, 0.5 * float(np.median(fam))) if fam else floor
                n[name] = max(sd[name], floor) if math.isfinite(sd[name]) else floor
            noise.append(n)
        return noise

    def residuals(self, values, kinds, seed=FIT_SEED):
        tare_only = kinds == ["tare"]
        use = [li for li, ls in enumerate(self.log_stats) if any(v[1] in kinds for v in ls.values())]
        sims = dict(zip(use, self.rep.all_stats([self.logs[li] for li in use], values, seed, tare_only)))
        r, names = [], []
        for li in use:
            ls, sim = self.log_stats[li], sims[li]
            for name, (v, kind, _) in ls.items():
                if kind not in kinds:
                    continue
                sv = sim.get(name, float("nan"))
                r.append((sv - v) / (math.sqrt(2.0) * self.noise[li][name]) if math.isfinite(sv) else 30.0)
                names.append((li, name))
        return np.array(r), names

    def stage(self, keys, kinds, label):
        from scipy.optimize import minimize, minimize_scalar
        keys = [k for k in keys if k in self.bounds]
        if not keys:
            return
        lo = np.array([self.bounds[k][0] for k in keys]); hi = np.array([self.bounds[k][1] for k in keys])
        z0 = np.clip((np.array([self.values[k] for k in keys]) - lo) / (hi - lo), 0.0, 1.0)
        best = [None, math.inf]
        first = self.evals

        def cost(z):
            if self.evals - first >= self.max_evals:
                raise StopIteration
            self.evals += 1
            vals = dict(self.values)
            vals.update({k: float(lo[i] + np.clip(z[i], 0, 1) * (hi[i] - lo[i])) for i, k in enumerate(keys)})
            c = float(np.sum(np.square(self.residuals(vals, kinds)[0])))
            if c < best[1]:
                best[0], best[1] = vals, c
            print(f"  {label} eval {self.evals}: " + " ".join(f"{k.split('.')[1]}={vals[k]:.5g}" for k in keys)
                  + f" cost={c:.4g}", file=sys.stderr)
            return c
        n = len(keys)
        try:
            if n == 1:
                # One parameter: the start, then Brent's bounded search over +-0.15 of its range about it (about
                # 10 evaluations to 0.004 of the range, where Nelder-Mead took 45-50), moved once if the minimum
                # is at the window's inner edge. The statistics are rough at that scale: the best evaluation wins,
                # the start included.
                cost(z0)
                w0, w1 = max(0.0, z0[0] - 0.15), min(1.0, z0[0] + 0.15)
                for _ in range(2):
                    z = minimize_scalar(lambda v: cost([v]), bounds=(w0, w1), method="bounded",
                                        options={"xatol": 0.004}).x
                    if not ((z - w0 < 0.01 and w0 > 0.0) or (w1 - z < 0.01 and w1 < 1.0)):
                        break
                    w0, w1 = max(0.0, z - 0.15), min(1.0, z + 0.15)
            else:
                # fatol: a cost change below 1 (chi-square) is below the statistics' own resolution.
                simplex = [z0] + [np.clip(z0 + 0.15 * np.eye(n)[i] * (1 if z0[i] <= 0.8 else -1), 0, 1)
                                  for i in range(n)]
                minimize(cost, z0, method="Nelder-Mead", bounds=[(0.0, 1.0)] * n,
                         options={"initial_simplex": np.array(simplex), "xatol": 0.005, "fatol": 1.0,
                                  "maxfev": 60 * n})
        except StopIteration:
            print(f"  {label}: stopped at --max-evals {self.max_evals}", file=sys.stderr)
        print(f"calibrate: {label}: " + ", ".join(f"{k} {best[0][k]:.5g}" for k in keys) + f" (cost {best[1]:.4g}, "
              f"{self.evals - first} evaluations)", file=sys.stderr)
        if best[0] is not None:
            self.values = best[0]

    def uncertainty(self, kinds, cost, n):
        """1-sigma per parameter and the correlation matrix, from J of the residuals (central differences), the
        covariance scaled by the reduced chi-square where it exceeds 1 (the statistics' spread underestimated)."""
        keys = [k for k, _, _ in self.params]
        cols = []
        for k in keys:
            lo, hi = self.bounds[k]
            h = 0.02 * (hi - lo)
            up = dict(self.values); dn = dict(self.values)
            up[k] = min(hi, self.values[k] + h); dn[k] = max(lo, self.values[k] - h)
            cols.append((self.residuals(up, kinds)[0] - self.residuals(dn, kinds)[0]) / (up[k] - dn[k]))
        J = np.stack(cols, axis=1)
        try:
            cov = np.linalg.inv(J.T @ J)
        except np.linalg.LinAlgError:
            cov = np.linalg.pinv(J.T @ J)
        cov *= max(1.0, cost / max(1, n - len(keys)))
        sd = np.sqrt(np.clip(np.diag(cov), 0, None))
        corr = cov / np.outer(sd, sd) if np.all(sd > 0) else np.full_like(cov, float("nan"))
        return dict(zip(keys, sd.tolist())), corr, keys


def parse_params(spec):
    out = []
    for item in filter(None, spec.split(",")):
        parts = item.split(":")
        key = parts[0]
        if key not in PARAMS:
            usage(f"calibrate: --params {key}: expected one of {', '.join(PARAMS)}")
        lo, hi = PARAMS[key][:2]
        if len(parts) == 3:
            try:
                lo, hi = float(parts[1]), float(parts[2])
            except ValueError:
                usage(f"calibrate: --params {item}: LO and HI must be numbers")
        elif len(parts) != 1:
            usage(f"calibrate: --params {item}: give KEY or KEY:LO:HI")
        if not (math.isfinite(lo) and math.isfinite(hi) and lo < hi):
            usage(f"calibrate: --params {item}: expected finite LO < HI")
        out.append((key, lo, hi))
    return out


def stat_table(logs, log_stats, fit, values, kinds):
    sims = fit.rep.all_stats(logs, values, FIT_SEED)
    rows = []
    for li, (lg, ls) in enumerate(zip(logs, log_stats)):
        for name, (v, kind, _) in ls.items():
            if kind in kinds:
                sv = sims[li].get(name, float("nan"))
                n = fit.noise[li][name]
                rows.append({"log": os.path.basename(lg["path"]), "statistic": name, "kind": kind, "logged": v,
                             "simulated": sv, "noise": n, "residual": (sv - v) / (math.sqrt(2.0) * n)})
    return rows


def holdout_table(rep, logs, values):
    """Each held-out log's statistics (and its Hammerstein free-run e_RMS) against the mean of three replays at
    the fit."""
    rows = []
    runs = [rep.all_stats(logs, values, s, check=True) for s in NOISE_SEEDS[:3]]
    for li, lg in enumerate(logs):
        st = statistics(lg)
        e = hammerstein_e_rms(rep.stc, lg["path"], lg)
        if math.isfinite(e):
            st["aprbs.hammerstein_e_rms"] = (e, "check", 0.0)
        for name, (v, kind, _) in st.items():
            sv = float(np.mean([r[li].get(name, float("nan")) for r in runs]))
            rows.append({"log": os.path.basename(lg["path"]), "statistic": name, "kind": kind, "logged": v,
                         "simulated": sv, "relative": (sv - v) / v if v else float("nan")})
    return rows


def holdout_summary(rows):
    """The held-out logs at the fit in three numbers: the static map's rms difference over the held commands
    (x_Meas means, in), the LE's std (pooled over the held windows and APRBS parts) as simulated / logged, and the
    Hammerstein free-run e_RMS as simulated / logged."""
    def pick(suffix):
        return [(r["logged"], r["simulated"]) for r in rows if r["statistic"].endswith(suffix)
                and math.isfinite(r["logged"]) and math.isfinite(r["simulated"])]
    xm, xs, he = pick(".x_mean"), pick(".x_std"), pick(".hammerstein_e_rms")
    out = {}
    if xm:
        out["static_rms_in"] = float(np.sqrt(np.mean([(b - a) ** 2 for a, b in xm])))
    if xs:
        out["le_std_ratio"] = float(np.sqrt(np.mean([b * b for _, b in xs]) / np.mean([a * a for a, _ in xs])))
    if he:
        out["hammerstein_ratio"] = float(np.mean([b for _, b in he]) / np.mean([a for a, _ in he]))
    return out


def record_block(info):
    """The fit's record for the calibration file (`log_fit:`, declared and not read)."""
    lines = ["# What `stc calibrate --logs` fitted, from which logs, and how well (validation/calibrate/calibrate_logs.py).",
             "log_fit:"]
    lines.append("  logs: [" + ", ".join(json.dumps(os.path.basename(p)) for p in info["logs"]) + "]")
    lines.append("  fitted:")
    for k, v in info["fitted"].items():
        lines.append(f"    - {{key: {k}, value: {v['value']:.6g}, sigma: {v['sigma']:.3g}, start: {v['start']:.6g}}}")
    if info["held"]:
        lines.append("  not_informed: [" + ", ".join(info["held"]) + "]")
    lines.append(f"  cost: {info['cost']:.6g}")
    lines.append(f"  statistics: {info['n_stats']}")
    return "\n".join(lines) + "\n"


def write_report(d, info, rows, holdout, logs, rep, start, values):
    os.makedirs(d, exist_ok=True)
    L = ["# Calibration from rig logs", "", f"`{info['cmdline']}`", "",
         f"Logs: {', '.join(os.path.basename(p) for p in info['logs'])}; {info['n_stats']} statistics; "
         f"{info['replays']} replays in {info['wall_s']:.0f} s.", "", "## Parameters", "",
         "| key | start | fitted | 1 sigma |", "|---|---|---|---|"]
    for k, v in info["fitted"].items():
        L.append(f"| `{k}` | {v['start']:.5g} | {v['value']:.5g} | {v['sigma']:.2g} |")
    if info["held"]:
        L += ["", "Not informed by these logs (kept at the base's values): " + ", ".join(f"`{k}`" for k in info["held"])]
    if info["tradeoffs"]:
        L += ["", "Trade-offs (|correlation| > 0.8): " + "; ".join(info["tradeoffs"])]
    L += ["", "## Residuals", "", "r = (simulated - logged) / (sqrt 2 x the statistic's seed-to-seed spread).", "",
          "| log | statistic | logged | simulated | r |", "|---|---|---|---|---|"]
    for r in rows:
        L.append(f"| {r['log']} | {r['statistic']} | {r['logged']:.5g} | {r['simulated']:.5g} | {r['residual']:+.2f} |")
    if holdout:
        h = info.get("holdout_summary", {})
        L += ["", "## Held-out logs", "",
              "Static map (x_Meas means over the held commands): rms difference "
              f"{h.get('static_rms_in', float('nan')):.3f} in; the LE's std simulated / logged "
              f"{h.get('le_std_ratio', float('nan')):.3f}; the Hammerstein free-run e_RMS simulated / logged "
              f"{h.get('hammerstein_ratio', float('nan')):.3f}.", "",
              "| log | statistic | logged | simulated | relative |", "|---|---|---|---|---|"]
        for r in holdout:
            L.append(f"| {r['log']} | {r['statistic']} | {r['logged']:.5g} | {r['simulated']:.5g} | {r['relative']:+.1%} |")
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, ax = plt.subplots(1, 2, figsize=(11, 4))
        for li, lg in enumerate(logs):
            ls = statistics(lg)
            sim0 = rep.stats(lg, start, FIT_SEED); sim1 = rep.stats(lg, values, FIT_SEED)
            held = sorted({n.split(".")[0] for n in ls if n.startswith("held") and n.endswith("x_mean")},
                          key=lambda h: int(h[4:]))
            if held:
                ax[0].plot([ls[f"{h}.x_mean"][0] for h in held], "ko-" if li == 0 else "k^-", label=f"logged {li + 1}")
                ax[0].plot([sim0.get(f"{h}.x_mean", np.nan) for h in held], "b--", label=f"start {li + 1}")
                ax[0].plot([sim1.get(f"{h}.x_mean", np.nan) for h in held], "r-", label=f"fitted {li + 1}")
            if "tare.p1" in ls:
                st = np.arange(1, 14)
                ax[1].plot(st, [ls[f"tare.p{i}"][0] for i in st], "ko", label=f"logged {li + 1}")
                ax[1].plot(st, [sim0.get(f"tare.p{i}", np.nan) for i in st], "b--", label="start")
                ax[1].plot(st, [sim1.get(f"tare.p{i}", np.nan) for i in st], "r-", label="fitted")
        ax[0].set_xlabel("held command (in order)"); ax[0].set_ylabel("x_Meas mean, in"); ax[0].legend(fontsize=7)
        ax[1].set_xlabel("station"); ax[1].set_ylabel("tare p / P0"); ax[1].legend(fontsize=7)
        fig.tight_layout(); fig.savefig(os.path.join(d, "static.png"), dpi=90); plt.close(fig)
        L += ["", "![static map and tare profile](static.png)"]
        from scipy.signal import welch
        for li, lg in enumerate(logs[:6]):
            sim = rep.replay_file(lg, values, FIT_SEED, os.path.join(d, f"replay-{li + 1}.h5"))
            fig, ax = plt.subplots(1, 2, figsize=(11, 3.6), gridspec_kw={"width_ratios": [2, 1]})
            ax[0].plot(lg["t"], lg["x"], "k-", lw=0.6, label="logged")
            ax[0].plot(sim["t"], sim["x"], "r-", lw=0.6, alpha=0.7, label="simulated at the fit")
            ax[0].set_xlabel("t, s"); ax[0].set_ylabel("x_Meas, in"); ax[0].legend(fontsize=7)
            ax[0].set_title(os.path.basename(lg["path"]), fontsize=9)
            seg = segments(lg)
            spans = seg["held"] + ([seg["aprbs"]] if seg["aprbs"] else [])
            if spans:
                a, b = max(spans, key=lambda w: w[1] - w[0])
                for series, style, lab in ((lg["x"], "k-", "logged"), (sim["x"], "r-", "simulated")):
                    xs = np.nan_to_num(series[a:b] - np.nanmean(series[a:b]))
                    f, pxx = welch(xs, fs=lg["rate"], nperseg=min(1024, len(xs)))
                    ax[1].loglog(f[1:], pxx[1:], style, lw=0.8, label=lab)
                ax[1].set_xlabel("f, Hz"); ax[1].set_ylabel("PSD of x_Meas, in²/Hz"); ax[1].legend(fontsize=7)
                ax[1].set_title(f"{(b - a) / lg['rate']:.1f} s from t = {a / lg['rate']:.1f} s", fontsize=9)
            fig.tight_layout(); fig.savefig(os.path.join(d, f"log-{li + 1}.png"), dpi=90); plt.close(fig)
            os.unlink(os.path.join(d, f"replay-{li + 1}.h5"))
            L += ["", f"![{os.path.basename(lg['path'])}: x_Meas and its spectrum, logged and simulated](log-{li + 1}.png)"]
    except Exception as e:  # a figure is a convenience; the table is the report
        L += ["", f"(figures not drawn: {e})"]
    with open(os.path.join(d, "REPORT.md"), "w") as f:
        f.write("\n".join(L) + "\n")


def announce(logs, log_stats):
    """Says per log what it informs, what it lacks and which stations it leaves out."""
    for lg, ls in zip(logs, log_stats):
        name, seg = os.path.basename(lg["path"]), segments(lg)
        dead = dead_stations(lg)
        if dead:
            print(f"calibrate: {name}: station(s) {', '.join(map(str, dead))} excluded (a NaN, or a reading that "
                  "never moves: a dead or stuck channel)", file=sys.stderr)
        lacks = ([] if seg["tare"] else ["tare (run_sequence.tare_s >= 0.4 s)"]) + \
                ([] if seg["held"] else [f"held command (>= {HELD_MIN_S:g} s)"]) + \
                ([] if seg["aprbs"] else [f"APRBS programme (>= {APRBS_CHANGES} command changes)"])
        optical = (f"; its optical LE track: {len(lg['optical'][0])} frames, "
                   f"{sum('.xo_' in n or '.dxo' in n for n in ls)} statistics") if "optical" in lg else ""
        print(f"calibrate: {name}: informs {', '.join(kinds_of(ls)) or 'nothing'} ({len(ls)} statistics{optical})"
              + (f"; it has no {', no '.join(lacks)}" if lacks else ""), file=sys.stderr)


def run_fit(fit, informed, fitted):
    """The stages in turn, pass after pass (the spreads re-estimated after the first), until a pass moves no
    parameter by more than 1 % of its range (at most three); → (cost, n, sd, trade-offs).
    The coupling between the families (the forcing's level shifts the LE's mean on the static map; the friction
    shows in the tare and in the held ratios) is settled by the passes, each stage fitting its family at the
    others' latest values. No joint fit of everything on every statistic: there the ~1000 static statistics,
    whose realisation at a fixed seed changes with every parameter, outweigh the dozen unsteady ones, and a
    joint Nelder-Mead moved the forcing's sigma by -70 % to chase the static statistics' seed noise (ten
    library logs: from about 1160 at the start, static 975 + tare 175 + unsteady ~10, to 982)."""
    kinds_all = sorted(informed)
    for pass_ in (1, 2, 3):
        before = dict(fit.values)
        for label, keys, kinds in STAGES:
            kinds = [k for k in kinds if k in informed]
            if kinds:
                fit.stage(keys, kinds, f"{label} (pass {pass_})")
        moved = [k for k, _, _ in fitted
                 if abs(fit.values[k] - before[k]) > 0.01 * (fit.bounds[k][1] - fit.bounds[k][0])]
        if pass_ == 1:
            # A statistic's spread depends on where the LE sits and how hard it is forced: estimated again at
            # the first pass's values, the stages rerun with it.
            fit.noise = fit.seed_noise()
        elif not moved:
            break
    r, _ = fit.residuals(fit.values, kinds_all)
    cost = float(np.sum(r * r))
    sd, corr, keys = fit.uncertainty(kinds_all, cost, len(r))
    trade = [f"{keys[i]} ~ {keys[j]} ({corr[i, j]:+.2f})" for i in range(len(keys)) for j in range(i + 1, len(keys))
             if math.isfinite(corr[i, j]) and abs(corr[i, j]) > 0.8]
    if "unsteadiness.throat_sigma" in keys and "unsteadiness.throat_tau_s" not in keys:
        q = fit.values["unsteadiness.throat_sigma"] ** 2 * section_value(fit.rep.base, "unsteadiness.throat_tau_s")
        trade.append("unsteadiness.throat_sigma ~ unsteadiness.throat_tau_s (held): the LE's statistics fix "
                     f"sigma^2 tau = {q:.4g} s")
    return cost, len(r), sd, trade


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--logs", nargs="+", required=True)
    ap.add_argument("--holdout", nargs="*", default=[])
    ap.add_argument("--params", default=DEFAULT_PARAMS)
    ap.add_argument("--base", default=os.path.join(ROOT, "data", "plant_calibration.yaml"))
    ap.add_argument("-o", "--out", required=True)
    ap.add_argument("--report", default="")
    ap.add_argument("--json", action="store_true")
    ap.add_argument("--stc", default=os.path.join(ROOT, "build", "default", "app", "stc"))
    ap.add_argument("--work", default=os.path.join(ROOT, "build", "default", "validation", "calibrate_logs"))
    ap.add_argument("--max-evals", type=int, default=150, help="most evaluations per stage")
    ap.add_argument("--jobs", type=int, default=2)
    a = ap.parse_args()
    t_start = time.time()
    params = parse_params(a.params)
    try:
        logs = [read_log(p) for p in a.logs]
        holdout = [read_log(p) for p in a.holdout]
    except LogError as e:
        usage(f"calibrate: {e}")
    log_stats = [statistics(lg) for lg in logs]
    informed = {k for ls in log_stats for k in kinds_of(ls)}
    announce(logs, log_stats)
    fitted = [(k, lo, hi) for k, lo, hi in params if PARAMS[k][2] in informed]
    held = [k for k, _, _ in params if PARAMS[k][2] not in informed]
    if held:
        print(f"calibrate: not informed by these logs, kept at the base's values: {', '.join(held)}", file=sys.stderr)
    if not fitted:
        usage("calibrate: the logs inform none of the parameters asked for (" + ", ".join(k for k, _, _ in params)
              + "): they need a tare, held commands or an APRBS programme; nothing written")
    rep = Replayer(os.path.abspath(a.stc), os.path.abspath(a.work), a.jobs, os.path.abspath(a.base))
    fit = Fit(rep, logs, log_stats, fitted, a.max_evals)
    start = dict(fit.values)
    cost, n_stats, sd, trade = run_fit(fit, informed, fitted)
    cmdline = "stc calibrate --logs " + " ".join(a.logs) + f" -o {a.out}"
    info = {"cmdline": cmdline, "logs": [lg["path"] for lg in logs], "held": held, "cost": cost, "n_stats": n_stats,
            "fitted": {k: {"value": fit.values[k], "sigma": sd[k], "start": start[k]} for k, _, _ in fitted},
            "tradeoffs": trade, "replays": rep.runs, "evaluations": fit.evals}
    cal_path, _ = rep.candidate(fit.values)
    head = (f"# Fitted from rig logs by `stc calibrate --logs` (validation/calibrate/calibrate_logs.py, revision "
            f"{CAL.git_revision()}), cost {cost:.4g} over {n_stats} statistics:\n# {cmdline}\n")
    with open(a.out, "w") as f:
        f.write(head + open(cal_path).read().rstrip("\n") + "\n" + record_block(info))
    rows = stat_table(logs, log_stats, fit, fit.values, sorted(informed))
    hrows = holdout_table(rep, holdout, fit.values) if holdout else []
    info["holdout_summary"] = holdout_summary(hrows) if hrows else {}
    if hrows:
        print("calibrate: held-out logs at the fit: " + ", ".join(
            f"{k} {v:.3g}" for k, v in info["holdout_summary"].items()), file=sys.stderr)
    info["wall_s"] = time.time() - t_start
    if a.report:
        write_report(a.report, info, rows, hrows, logs, rep, start, fit.values)
    print(f"calibrate: wrote {a.out}: " + ", ".join(f"{k} {v['value']:.5g} ± {v['sigma']:.2g}" for k, v in info["fitted"].items())
          + f" (cost {cost:.4g}, {fit.evals} evaluations, {rep.runs} replays, {info['wall_s']:.0f} s)", file=sys.stderr)
    if a.json:
        print(json.dumps({**info, "output": os.path.abspath(a.out), "statistics": rows, "holdout": hrows}, indent=1,
                         default=float))
    return 0


if __name__ == "__main__":
    sys.exit(main())
