#!/usr/bin/python3
"""Beyond the rig: the delay-compensated controllers (variants lqr and lqg, docs/results/beyond-the-rig.md) against the
rig-equivalent loop (variant rig, the Ch VI controllers of Tables 6.1-6.7) on the same scenarios, noise, seeds
and dwell.
    validation/beyond/beyond_tables.py [--stc build/default/app/stc] [--out DIR] [--seeds N] [--runs N]
                                       [--only schedule,step,disturbances,campaign]
Every run is a library scenario (scenarios/library/) with only its controller file replaced (and, where said, a
seed or the throat forcing off); the campaigns are validation/beyond/campaign_{rig,lqr,lqg}.yaml. Prints the
tables, writes DIR/beyond_tables.md and its figures. Exit 1 when a criterion fails; a criterion that the
schedule's own bound makes unreachable (e_RMS <= 0.75 in) is reported, with the bound, and does not fail the run.
"""
import argparse
import hashlib
import os
import re
import subprocess
import sys
from concurrent.futures import ThreadPoolExecutor

import h5py
import numpy as np
import yaml

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
sys.path.insert(0, os.path.dirname(HERE))
from control_tables import D_IN, LIB, Log, Report, edited, finish, moving_mean, run_text, settling_s  # noqa: E402

CONTROLLERS = {"rig": None, "lqr": "beyond_lqr.yaml", "lqg": "beyond_lqg.yaml", "lqg-gov": "beyond_lqg_governed.yaml",
               "lqg-tpl": "beyond_lqg_template.yaml"}
NEW = ("lqr", "lqg", "lqg-gov", "lqg-tpl")
GOVERNED = ("lqg-gov", "lqg-tpl")  # with the constraint layer
# The controllers that measure with the template method (its scenario's measurement names the template); their
# schedule bound is taken on that method's x_Meas.
TEMPLATE = os.path.join(ROOT, "data", "le_template_1khz.yaml")
USES_TEMPLATE = ("lqg-tpl",)
SCHEDULE = {"6.10": 4.54, "6.11": 5.77, "6.12": 7.01}
SCHEDULE_TARGETS = [4, 8, 6, 12, 10, 16, 14, 18]
SCHEDULE_SEEDS = 8
# The seeds of the tables; a tuning (sweep_integral.py) runs others.
SCHEDULE_SEED0, STEP_SEED0, DISTURBANCE_SEED0 = 8100, 6200, 7000
DISTURBANCES = ["6.17", "6.19", "6.21", "6.23", "fig6.17-on"]
# Set points beyond what the branch holds with the disturbance in place are moved into reach here (not in the
# library, whose runs are the dissertation's): 6.17's 15.75 in lies beyond the 15.6 in the branch holds with the hole
# open at Re 4.5 (the reach table), so no loop can hold it but on average with the command at its limit.
REACHABLE_X_DES = {"6.17": 15.0}
# The targets (the beyond-the-rig issue): the best controller's schedule e_RMS within 1.10 x the bound and 0.70 x
# the rig loop's; with the constraint layer within 1.20 x the bound and no passage of the LE upstream of station 1
# longer than 50 ms.
BOUND_RATIO, RIG_RATIO, GOVERNED_BOUND_RATIO, PASSAGE_MAX_S = 1.10, 0.70, 1.20, 0.050
STATION1_IN = 2.57
OVERSHOOT_MAX, SETTLING_MAX = 10.0, 0.4


def with_template(text, method=False):
    """A scenario's text whose measurement names the template (method: the template is also the logged method)."""
    text = text.replace("measurement: {", "measurement: {template: " + TEMPLATE + ", ", 1)
    return text.replace("method: rise_50", "method: template", 1) if method else text


class Runner:
    def __init__(self, stc, work, jobs):
        self.stc, self.work, self.jobs = stc, work, jobs

    def path(self, family, ctrl, seed=None, quiet=False, calm=False, null=False):
        tag = f"{family}-{ctrl}" + (f"-s{seed}" if seed is not None else "") + ("-quiet" if quiet else "")
        tag += f"-x{REACHABLE_X_DES[family]:g}" if family in REACHABLE_X_DES else ""
        return os.path.join(self.work, tag + ("-calm" if calm else "") + ("-null" if null else "") + ".h5")

    def run(self, family, ctrl, seed=None, quiet=False, calm=False, null=False):
        """scenarios/library/FAMILY.yaml with the controller `ctrl` → log path (cached in the work folder).
        calm: without its disturbances (the hole, the P0 profile); null: instead of them, a P0 change of
        0.01 psia (nothing, but enough to make the run's noise response part from the calm run's)."""
        log = self.path(family, ctrl, seed, quiet, calm, null)
        if os.path.exists(log):
            return log
        text = open(os.path.join(LIB, family + ".yaml")).read()
        if family in REACHABLE_X_DES:
            text = re.sub(r"^x_des:\n  steps: \[\[0, [0-9.]+\]\]", f"x_des:\n  steps: [[0, {REACHABLE_X_DES[family]}]]", text,
                          count=1, flags=re.M)
        if CONTROLLERS[ctrl]:  # a file of the library's controllers/, or an absolute path (sweep_integral.py)
            path = CONTROLLERS[ctrl] if os.path.isabs(CONTROLLERS[ctrl]) else "controllers/" + CONTROLLERS[ctrl]
            text = re.sub(r"file: controllers/\S+?\.yaml", "file: " + path, text)
        if ctrl in USES_TEMPLATE:
            text = with_template(text)
        if calm or null:
            text = re.sub(r"^disturbances:\n(  .*\n?)*", "", text, flags=re.M)
            assert "disturbances" not in text.split("description")[-1].split("\n", 1)[1], family
        if null:
            p0 = re.search(r"p0_psia: ([0-9.]+)", text).group(1)
            text += f"disturbances:\n  p0_profile: [[0, {p0}], [6.0, {p0}], [10.0, {float(p0) - 0.01}]]\n"
        return run_text(self.stc, edited(text, seed, quiet, family), self.work, log)

    def many(self, specs):
        with ThreadPoolExecutor(self.jobs) as ex:
            return list(ex.map(lambda s: self.run(*s), specs))


def engaged_error(g):
    return g.x_meas[g.on] - g.x_des[g.on]


def dwells(g):
    on = np.flatnonzero(g.on)
    edges = sorted(set([on[0]] + list(np.flatnonzero(np.diff(g.x_des) != 0) + 1) + [len(g.t)]))
    return [(a, b) for a, b in zip(edges[:-1], edges[1:]) if a >= on[0]]


# ---- the schedule's transient bound ------------------------------------------------------------------------
SERVO = (1.6958, -0.7189, 0.012204, 0.0109)


def lag_response(x0, v, tau, delay=18):
    """x_LE of the loop model (u_NL units): v → delay → Eq 3.2 → first-order lag τ, from rest at x0."""
    from scipy.signal import lfilter
    a1, a2, b1, b2 = SERVO
    al = np.exp(-1e-3 / tau)
    dv = np.concatenate([np.zeros(delay), np.asarray(v, dtype=float) - x0])[:len(v)]
    s = lfilter([0.0, b1, b2], [1.0, -a1, -a2], dv)
    return x0 + lfilter([0.0, 1.0 - al], [1.0, -al], s)


def step_ise_bound(x0, x1, lo, hi, tau, n=2000):
    """The least ISE (in² s) of a step x0 → x1 when the command may use its whole range [lo, hi] (u_NL units):
    bang-bang, the extreme until a switching time and then the target, the switching time optimised. Noise-free
    and with the model exact: no causal controller does better."""
    x1 = min(max(x1, lo), hi)
    ext = hi if x1 > x0 else lo
    best = np.inf
    for ns in range(0, 400):
        v = np.full(n, x1)
        v[:ns] = ext
        best = min(best, float(np.sum((lag_response(x0, v, tau) - x1) ** 2) * 1e-3))
    return best


def schedule_bound(x0, targets, lo, hi, tau, dwell_s, n_engaged):
    """e_RMS lower bound of a schedule: Σ step bounds / engaged time (the set points beyond the branch count)."""
    ise, xs = 0.0, [x0] + list(targets)
    for a, b in zip(xs[:-1], xs[1:]):
        a = min(max(a, lo), hi)
        ise += step_ise_bound(a, b, lo, hi, tau) + max(0.0, b - hi) ** 2 * dwell_s + max(0.0, lo - b) ** 2 * dwell_s
    return np.sqrt(ise / (n_engaged * 1e-3))


def poly(c, x):
    return sum(ci * x ** i for i, ci in enumerate(c))


def nearest_point(p0):
    """The lqg controller's schedule point nearest P0 (a dict of beyond_lqg.yaml)."""
    with open(os.path.join(LIB, "controllers", "beyond_lqg.yaml")) as f:
        cfg = yaml.safe_load(f)["controller"]["state_feedback"]
    return min(cfg["schedule"], key=lambda p: abs(p["p0_psia"] - p0))


def open_loop(text, angle):
    """A library scenario's text without its controller, the ramp held at `angle` (deg, as written)."""
    text = re.sub(r"^controller: .*\n", "", text, flags=re.M)
    return re.sub(r"^  steps: \[\[0, 17\]\]", f"  steps: [[0, {angle}]]", text, count=1, flags=re.M)


def schedule_point(p0):
    pt = nearest_point(p0)
    lo, hi = poly(pt["static_map"], pt["phi_max_deg"]), poly(pt["static_map"], pt["phi_min_deg"])
    return lo, hi, float(np.mean(pt["le_tau_s"]))


# ---- the noise's minimum-variance bound (Harris 1989) ------------------------------------------------------
MV_DELAY = 20  # samples from a command to x_LE in the loop model: 18 registers, the servo's one, the LE lag's one
MV_AR_ORDER = 40


def harris_sigma(y, d=MV_DELAY, p=MV_AR_ORDER):
    """The least rms any linear controller with a d-sample delay leaves of a disturbance y (the Harris index's
    minimum-variance benchmark): fit AR(p) by least squares, expand it as an MA, keep the first d terms; they are
    the part of y no command can reach before it is there."""
    y = np.asarray(y, dtype=float) - np.mean(y)
    x = np.column_stack([y[p - i:len(y) - i] for i in range(1, p + 1)])
    a, *_ = np.linalg.lstsq(x, y[p:], rcond=None)
    s2 = float(np.var(y[p:] - x @ a))
    h = np.zeros(d)
    h[0] = 1.0
    for j in range(1, d):
        h[j] = float(np.dot(a[:j][:p], h[j - 1::-1][:p]))
    return float(np.sqrt(s2 * np.sum(h ** 2)))


def schedule_mv_bound(run, family, p0, targets, template=False):
    """The noise part of the schedule's bound: at each set point, x_Meas of an open-loop run (the library's
    noise, the ramp at the angle where the schedule point's map gives the set point, or the branch's end) and its
    minimum-variance rms; → the rms over the set points (equal dwells) and the per-set-point values. `template`: the
    template method's x_Meas instead of the scenario's method."""
    from scipy.optimize import brentq
    pt = nearest_point(p0)
    lo, hi = pt["phi_min_deg"], pt["phi_max_deg"]
    base = open(os.path.join(LIB, family + ".yaml")).read()
    base = re.sub(r"^x_des:\n(  .*\n)*", "", base, flags=re.M)
    base = re.sub(r"^duration_s: .*$", "duration_s: 14.0", base, flags=re.M)

    def one(x):
        f = lambda phi: poly(pt["static_map"], phi) - x  # noqa: E731
        phi = lo if f(lo) <= 0 else hi if f(hi) >= 0 else brentq(f, lo, hi)  # decreasing map
        text = open_loop(base, f"{phi:.4f}")
        if template:
            text = with_template(text, method=True)
        tag = "-tpl" if template else ""
        g = Log(run_text(run.stc, text, run.work, os.path.join(run.work, f"{family}-mv{tag}-{x:g}.h5")))
        return harris_sigma(g.x_meas[g.t > 4.0])
    with ThreadPoolExecutor(run.jobs) as ex:
        sig = list(ex.map(one, targets))
    return float(np.sqrt(np.mean(np.square(sig)))), sig


def code_key(stc):
    """sha1 (10 hex digits) of the stc binary, the library's scenarios and controller files, the template and the
    calibration."""
    h = hashlib.sha1()
    files = [stc, TEMPLATE, os.path.join(ROOT, "data", "plant_calibration.yaml")]
    for folder in (LIB, os.path.join(LIB, "controllers")):
        files += sorted(os.path.join(folder, f) for f in os.listdir(folder) if f.endswith(".yaml"))
    for path in files:
        with open(path, "rb") as f:
            h.update(f.read())
    return h.hexdigest()[:10]


# ---- the sections ------------------------------------------------------------------------------------------
def passages(g, limit_in=STATION1_IN):
    """The engaged stretches with the true LE upstream of `limit_in` → their lengths, s."""
    ahead = np.concatenate([[0], (g.on & (g.x < limit_in)).astype(int), [0]])
    d = np.diff(ahead)
    return (np.flatnonzero(d == -1) - np.flatnonzero(d == 1)) / g.fs


def schedule_stats(g, x_ref=None):
    """One schedule run's numbers (e = x_Meas − x_Des over the engaged samples, as Table 6.3)."""
    e = engaged_error(g)
    dw = dwells(g)
    later = np.concatenate([g.x_meas[a:b] - g.x_des[a:b] for a, b in dw[1:]])
    halves = np.concatenate([g.x_meas[(a + b) // 2:b] - g.x_des[(a + b) // 2:b] for a, b in dw])
    means = [float(np.mean(g.x_meas[(a + b) // 2:b] - g.x_des[(a + b) // 2:b])) for a, b in dw]
    a4, b4 = dw[0]  # the 4 in set point (the first dwell), its second half
    h4 = slice((a4 + b4) // 2, b4)
    p = passages(g)
    return dict(e=float(np.sqrt(np.mean(e ** 2))), later=float(np.sqrt(np.mean(later ** 2))),
                steady=float(np.sqrt(np.mean(halves ** 2))), worst=max(means, key=abs),
                truth=float(np.sqrt(np.mean((g.x[g.on] - g.x_des[g.on]) ** 2))),
                unst=int(np.sum(np.diff(g.unstarted.astype(int)) > 0)),
                passages=len(p), long=int(np.sum(p > PASSAGE_MAX_S)), longest=float(np.max(p, initial=0.0)),
                meas4=float(np.mean(g.x_meas[h4])), x4=float(np.mean(g.x[h4])),
                ahead4=float(np.mean(g.x[h4] < STATION1_IN)),
                ref4=float(np.nanmean(x_ref[h4])) if x_ref is not None else float("nan"))


def x_ref_of(path):
    with h5py.File(path, "r") as f:
        return f["control/x_ref_in"][:] if "control/x_ref_in" in f else None


def section_schedule(run, rep, figs):
    rep.line(f"## The x_Des schedule {SCHEDULE_TARGETS} in, 2 s dwell (runs 6.10-6.12), {SCHEDULE_SEEDS} seeds")
    rep.line("e = x_Meas − x_Des over the engaged samples, as Table 6.3, the mean over the seeds (± their std). 'after "
             "the first': without the first dwell, whose step is the engagement from the open-loop LE. 'steady': the "
             "second half of each dwell. 'passages': the stretches with the true LE upstream of station 1 (2.57 in), "
             f"all seeds together, and those longer than {1e3 * PASSAGE_MAX_S:.0f} ms. At x_Des 4 in (the second half of "
             "the first dwell): the reference the loop tracked (lqg-gov, lqg-tpl: the constraint layer's), the mean x_Meas, the "
             "mean true LE and the share of samples with the LE upstream of station 1. 'transient bound': the least "
             "e_RMS of any causal controller on this schedule with the command inside the map's branch, the model exact "
             "and no noise (each step driven bang-bang with the best switching time; from the first seed's engagement "
             "LE). 'noise bound': the least rms any linear controller with the loop's "
             f"{MV_DELAY}-sample delay leaves of x_Meas's fluctuation (Harris's minimum-variance benchmark: an AR fit "
             f"of open-loop x_Meas at each set point, its first {MV_DELAY} MA terms; rms over the set points), taken "
             "on the x_Meas of the controller's own method (lqg-tpl: the template method; the others: rise_50). "
             "'bound': the two in quadrature, as the step responses and the noise add in a linear loop. The best "
             "controller is the one nearest its bound.")
    rep.line()
    seeds = [SCHEDULE_SEED0 + s for s in range(SCHEDULE_SEEDS)]
    specs = [(fam, c, sd) for fam in SCHEDULE for c in CONTROLLERS for sd in seeds]
    stats, logs = {}, {}
    for (fam, c, sd), p in zip(specs, run.many(specs)):
        g = Log(p)
        stats.setdefault((fam, c), []).append(schedule_stats(g, x_ref_of(p)))
        if sd == seeds[0]:
            logs[fam, c] = g
    rows, res = [], {}
    for fam, re_e6 in SCHEDULE.items():
        p0 = 22.85 * re_e6 / 7.01
        g0 = logs[fam, "rig"]
        x0 = float(np.mean(g0.x[(g0.t >= 2.5) & (g0.t < 3.0)]))
        lo, hi, tau = schedule_point(p0)
        n_on = int(g0.on.sum())
        bound0 = schedule_bound(x0, SCHEDULE_TARGETS, lo, hi, tau, 2.0, n_on)
        noise_rise, _ = schedule_mv_bound(run, fam, p0, SCHEDULE_TARGETS)
        noise_tpl, _ = schedule_mv_bound(run, fam, p0, SCHEDULE_TARGETS, template=True)
        for c in CONTROLLERS:
            noise = noise_tpl if c in USES_TEMPLATE else noise_rise
            bound = float(np.hypot(bound0, noise))
            st = stats[fam, c]
            m = {k: float(np.mean([x[k] for x in st])) for k in st[0]}
            m.update(e_sd=float(np.std([x["e"] for x in st])), passages=sum(x["passages"] for x in st),
                     long=sum(x["long"] for x in st), longest=max(x["longest"] for x in st),
                     unst=sum(x["unst"] for x in st), worst=max((x["worst"] for x in st), key=abs),
                     bound=bound, bound0=bound0, noise=noise)
            res[fam, c] = m
            rows.append([fam, f"{re_e6:.2f}", c, f"{m['e']:.3f} ± {m['e_sd']:.3f}", f"{m['e'] / bound:.2f}",
                         f"{m['e'] / res[fam, 'rig']['e']:.2f}" if c != "rig" else "1", f"{m['later']:.2f}",
                         f"{m['steady']:.2f}", f"{m['worst']:+.2f}", f"{m['truth']:.2f}", str(m["unst"]),
                         f"{m['passages']} / {m['long']}", f"{1e3 * m['longest']:.0f}",
                         "" if np.isnan(m["ref4"]) else f"{m['ref4']:.2f}", f"{m['meas4']:.2f}", f"{m['x4']:.2f}",
                         f"{100 * m['ahead4']:.2f} %", f"{bound0:.2f}", f"{noise:.2f}", f"{bound:.2f}"])
    rep.table(["run", "Re, 1e6/ft", "controller", "e_RMS", "/ bound", "/ rig's", "after the first", "steady e_RMS",
               "worst steady mean", "truth e_RMS", "unstarts", "passages / > 50 ms", "longest, ms", "x_ref at 4",
               "x_Meas at 4", "x_LE at 4", "upstream of st. 1 at 4", "transient bound", "noise bound", "bound"], rows)
    for fam in SCHEDULE:
        rig = res[fam, "rig"]
        best = min(NEW, key=lambda c: res[fam, c]["e"] / res[fam, c]["bound"])
        r = res[fam, best]
        rep.check(r["e"] <= BOUND_RATIO * r["bound"], f"run {fam}: the best ({best}) e_RMS {r['e']:.3f} in ≤ "
                                                       f"{BOUND_RATIO} × the bound {r['bound']:.3f}")
        rep.check(r["e"] <= RIG_RATIO * rig["e"], f"run {fam}: the best ({best}) e_RMS {r['e']:.3f} in ≤ {RIG_RATIO} × "
                                                  f"the rig loop's {rig['e']:.3f}")
        for c in GOVERNED:
            gv = res[fam, c]
            rep.check(gv["long"] == 0, f"run {fam} {c}: no passage upstream of station 1 longer than "
                                       f"{1e3 * PASSAGE_MAX_S:.0f} ms in {SCHEDULE_SEEDS} seeds (longest "
                                       f"{1e3 * gv['longest']:.0f} ms)")
            rep.check(gv["e"] <= GOVERNED_BOUND_RATIO * gv["bound"], f"run {fam} {c}: e_RMS {gv['e']:.3f} in ≤ "
                                                                     f"{GOVERNED_BOUND_RATIO} × the bound {gv['bound']:.3f}")
        for c in NEW:
            rep.line(f"- run {fam} {c}: the largest steady mean error {res[fam, c]['worst']:+.2f} in against the LE's "
                     f"own oscillation ({res[fam, c]['steady']:.2f} in rms)")
    rep.line()
    figs.append(("beyond_schedule.png", plot_schedule, logs))
    return res


def section_step(run, rep, figs, seeds):
    rep.line("## Step 5 → 15 in (run 6.2, Re 7.0; the rig loop at Table 6.1's K_I 0.0075)")
    rep.line("Quiet: the throat forcing off (the transducer chain on): the loop's own overshoot of the truth beyond "
             "15 in (% of the 10 in step) and settling to ±D/4. Noisy: the overshoot of the mean response over "
             f"{seeds} seeds within 1 s of the step (a single noisy run's largest excursion is its noise).")
    rep.line()
    rows, res, curves = [], {}, {}
    for c in CONTROLLERS:
        q = Log(run.run("6.2", c, quiet=True))
        logs = [Log(p) for p in run.many([("6.2", c, STEP_SEED0 + s) for s in range(seeds)])]
        xm = np.mean([g.x for g in logs], axis=0)
        w = q.window(6.0, 10.0)
        ov_q = max(0.0, 100.0 * np.max(q.x[w] - 15.0) / 10.0)
        st_q = settling_s(q, q.x, 6.0, 15.0, 10.0, D_IN / 4)
        w1 = q.window(6.0, 7.0)
        ov_n = max(0.0, 100.0 * np.max(xm[w1] - 15.0) / 10.0)
        res[c] = (ov_q, st_q, ov_n)
        curves[c] = (q.t, q.x, xm)
        rows.append([c, f"{ov_q:.1f} %", f"{st_q:.3f} s", f"{ov_n:.1f} %"])
    rep.table(["controller", "overshoot (quiet)", "settling ±D/4 (quiet)", f"overshoot of the {seeds}-seed mean"], rows)
    for c in NEW:
        ov_q, st_q, ov_n = res[c]
        rep.check(ov_q <= OVERSHOOT_MAX, f"{c}: overshoot {ov_q:.1f} % ≤ {OVERSHOOT_MAX:.0f} % (quiet)")
        rep.check(ov_n <= OVERSHOOT_MAX, f"{c}: overshoot of the seed mean {ov_n:.1f} % ≤ {OVERSHOOT_MAX:.0f} %")
        rep.check(st_q <= SETTLING_MAX, f"{c}: settling {st_q:.3f} s ≤ {SETTLING_MAX} s (quiet)")
    rep.line()
    figs.append(("beyond_step.png", plot_step, curves))
    return res


def reach(run, family, seeds):
    """The farthest downstream LE the plant holds with FAMILY's disturbance in place: open loop at the branch's
    end (the lowest angle of the lqg schedule point nearest the run's final P0; below it the LE moves upstream
    again). → (x_Des, the mean of the last 2.5 s with the throat forcing off, the same with it on over the seeds)."""
    text = open(os.path.join(LIB, family + ".yaml")).read()
    p0 = float(re.search(r"p0_psia: ([0-9.]+)", text).group(1))
    prof = re.search(r"p0_profile: (\[.*\])", text)
    if prof:
        p0 = yaml.safe_load(prof.group(1))[-1][1]
    x_des = float(re.search(r"x_des:\n  steps: \[\[0, ([0-9.]+)\]\]", text).group(1))  # the library's
    text = open_loop(text, nearest_point(p0)["phi_min_deg"])

    def last_mean(seed, quiet):
        tag = f"{family}-reach" + (f"-s{seed}" if seed is not None else "") + ("-quiet" if quiet else "")
        g = Log(run_text(run.stc, edited(text, seed, quiet, family), run.work, os.path.join(run.work, tag + ".h5")))
        return float(np.mean(g.x[g.t > g.t[-1] - 2.5]))
    with ThreadPoolExecutor(run.jobs) as ex:
        noisy = list(ex.map(lambda s: last_mean(DISTURBANCE_SEED0 + s, False), range(seeds)))
    return x_des, last_mean(None, True), float(np.mean(noisy))


def section_disturbances(run, rep, figs, seeds):
    rep.line("## The hole and the P0 decrease (runs 6.17, 6.19, 6.21, 6.23, Fig 6.17)")
    rep.line(f"The disturbance's effect on the LE, paired: x(t) of the run minus x(t) of the same run (same seed, so "
             f"the same noise) without the disturbance, averaged over {seeds} seeds and 100 ms. Peak excursion: its "
             "largest magnitude after 6 s (the hole opens, the P0 decrease starts). 'worst single': the largest "
             "peak of one seed's pair.")
    rep.line()
    rows, res, curves = [], {}, {}
    for fam in DISTURBANCES + ["null"]:
        for c in CONTROLLERS:
            specs = [(fam, c, DISTURBANCE_SEED0 + s) for s in range(seeds)]
            if fam == "null":  # the method's floor: fig6.17-on's runs with a P0 change of 0.01 psia
                specs = [("fig6.17-on", c, DISTURBANCE_SEED0 + s) for s in range(seeds)]
                with_d = [Log(p) for p in run.many([sp + (False, False, True) for sp in specs])]
            else:
                with_d = [Log(p) for p in run.many(specs)]
            without = [Log(p) for p in run.many([sp + (False, True) for sp in specs])]
            t = with_d[0].t
            diffs = [g.x - h.x for g, h in zip(with_d, without)]
            after = t > 6.0

            def peak(d):
                return float(np.max(np.abs(moving_mean(d, 100)[after][50:-50])))
            dm = np.mean(diffs, axis=0)
            dmeas = np.mean([np.nan_to_num(g.x_meas - h.x_meas) for g, h in zip(with_d, without)], axis=0)
            res[fam, c] = (peak(dm), max(peak(d) for d in diffs), peak(dmeas), float(np.mean(dm[t > t[-1] - 2.0])))
            curves[fam, c] = (t, dm)
        for c in CONTROLLERS:
            p, s, pm, off = res[fam, c]
            rows.append([fam, c, f"{p:.2f}", f"{p / res[fam, 'rig'][0]:.2f}", f"{s:.2f}", f"{pm:.2f}",
                         f"{pm / res[fam, 'rig'][2]:.2f}", f"{off:+.2f}"])
    rep.table(["run", "controller", "peak excursion, in", "/ rig's", "worst single pair, in",
               "the same of x_Meas, in", "/ rig's", "offset, last 2 s, in"], rows)
    rep.line("'null': fig6.17-on's pairs with the P0 decrease replaced by 0.01 psia: the floor of the paired method, "
             "the runs' noise responses parting once anything differs. 'of x_Meas': the same on the measurement the "
             "loops regulate. 'offset': the paired mean of the run's last 2 s. After fig6.17-on's P0 decrease the "
             "set point (15.75 in) lies nearer the branch's downstream end, and the noise drives lqr's and lqg's "
             "commands into the limit now and then: their integral freezes at every such clip, skips those samples' "
             "errors and leaves the LE below its undisturbed run, which is most of their peak there. lqg-gov integrates "
             "through the noise's clips (windup_in; docs/results/beyond-the-rig.md, 'Keeping the integral honest').")
    rep.line()
    rows = []
    for fam in DISTURBANCES:
        res[fam, "reach"] = x_des, x_quiet, x_noisy = reach(run, fam, seeds)
        used = f" → {REACHABLE_X_DES[fam]:.2f} here" if fam in REACHABLE_X_DES else ""
        rows.append([fam, f"{x_des:.2f}{used}", f"{x_quiet:.2f}", f"{x_noisy:.2f}"])
    rep.table(["run", "x_Des, in (the library's)", "farthest LE held with the disturbance, forcing off, in",
               f"the same with the forcing, {seeds}-seed mean, in"], rows)
    rep.line("The farthest LE: open loop at the branch's end (the lowest angle of the schedule point nearest the "
             "run's final P0), the disturbance in place, the mean of the last 2.5 s. Where it falls short of x_Des "
             "a loop can hold the set point only on average, with the command at its limit much of the time, and "
             "the LE's offset from the undisturbed run enters the paired excursion; such a set point is moved into "
             "reach for this comparison (→), the library's run keeps the dissertation's.")
    rep.line()
    for fam in DISTURBANCES:
        best = min(NEW, key=lambda c: res[fam, c][0])
        ratio = res[fam, best][0] / res[fam, "rig"][0]
        x_des, x_quiet, _ = res[fam, "reach"]
        used = REACHABLE_X_DES.get(fam, x_des)
        why = f"; x_Des {used:.2f} in is beyond the {x_quiet:.2f} in the branch holds quiet" if x_quiet < used else ""
        rep.check(ratio <= 0.5, f"{fam}: the best ({best}) peak excursion {res[fam, best][0]:.2f} in, {ratio:.2f} × the "
                                f"rig loop's {res[fam, 'rig'][0]:.2f} (≤ 0.5){why}")
    rep.line()
    figs.append(("beyond_disturbances.png", plot_disturbances, curves))
    return res


def read_results(path):
    with h5py.File(path, "r") as f:
        cols = f.attrs["columns"]
        cols = cols.decode() if isinstance(cols, bytes) else cols
        names = [c.strip() for c in cols.replace(",", " ").split()]
        t = f["runs/table"][:]
    return {c: t[:, i] for i, c in enumerate(names)}


def section_campaign(stc, out, rep, figs, runs):
    rep.line(f"## Robustness campaigns: {runs} runs each (validation/beyond/campaign_*.yaml)")
    rep.line("x_Des 12 → 8 → 15 → 10 in and the hole at 10 s; Re uniform over 4.5-7.6e6/ft, the controller's static "
             "gain and τ_LE ×U(0.8, 1.2) against the plant's, its delay +U{−5..5} samples, the noise seed: the same "
             "draws for every controller. e over the engaged samples; 'steady': the largest |mean error| over "
             "the last 20 % of a set point.")
    rep.line()
    data = {}
    for c in CONTROLLERS:
        camp = os.path.join(HERE, f"campaign_{c}.yaml")
        h5 = os.path.join(out, f"campaign_{c}-{runs}.h5")
        if not os.path.exists(h5):
            text = open(camp).read().replace("runs: 200", f"runs: {runs}")
            tmp = os.path.join(HERE, f".campaign_{c}_{os.getpid()}.yaml")  # beside the original: relative paths hold
            with open(tmp, "w") as f:
                f.write(text)
            try:
                subprocess.run([stc, "sweep", tmp, "-o", h5 + ".part", "-j", "2", "--quiet"], check=True,
                               stdout=subprocess.DEVNULL)
                os.replace(h5 + ".part", h5)
            finally:
                os.unlink(tmp)
        data[c] = read_results(h5)
    rows = []
    for c, d in data.items():
        for m in ("e_rms_meas_in", "e_rms_truth_in"):
            v = d[m]
            rows.append([c, m, f"{np.mean(v):.3f}", f"{np.percentile(v, 5):.3f}", f"{np.median(v):.3f}",
                         f"{np.percentile(v, 95):.3f}", f"{np.max(v):.3f}",
                         str(int(np.sum(d["unstarts"] > 0))), str(int(np.sum(d["exit_code"] != 0))),
                         f"{np.max(d['steady_error_in']):.2f}"])
    rep.table(["controller", "metric", "mean", "p5", "p50", "p95", "max", "runs with an unstart", "runs not completed",
               "worst steady error, in"], rows)
    for c in NEW:
        d = data[c]
        rep.check(int(np.sum(d["unstarts"] > 0)) == 0, f"{c}: no unstart in {runs} runs")
        rep.check(int(np.sum(d["exit_code"] != 0)) == 0, f"{c}: every run completed (no safe stop)")
        rep.check(float(np.max(d["steady_error_in"])) <= 0.5 * D_IN,
                  f"{c}: no instability: every set point held within 0.5 D (worst {np.max(d['steady_error_in']):.2f} in)")
        rep.check(float(np.max(d["e_rms_meas_in"])) < float(np.min(data["rig"]["e_rms_meas_in"])),
                  f"{c}: its worst e_RMS ({np.max(d['e_rms_meas_in']):.2f}) below the rig loop's best "
                  f"({np.min(data['rig']['e_rms_meas_in']):.2f})")
    rep.line()
    figs.append(("beyond_campaign.png", plot_campaign, data))
    return data


# ---- figures -----------------------------------------------------------------------------------------------
COLORS = {"rig": "tab:gray", "lqr": "tab:blue", "lqg": "tab:red", "lqg-gov": "tab:green", "lqg-tpl": "tab:purple"}


def plot_schedule(ax_fig, logs):
    fig, axs = ax_fig(3, 1, (11, 9))
    for ax, fam in zip(axs, SCHEDULE):
        for c in CONTROLLERS:
            g = logs[fam, c]
            ax.plot(g.t, g.x, lw=0.6, color=COLORS[c], label=c)
        ax.plot(g.t, g.x_des, "k", lw=1.0, label="x_Des")
        ax.set_xlim(2.5, g.t[-1]), ax.set_ylabel(f"{fam}: x_LE, in")
    axs[0].legend(ncol=4), axs[-1].set_xlabel("t, s")
    return fig


def plot_step(ax_fig, curves):
    fig, axs = ax_fig(1, 2, (11, 4))
    for c, (t, xq, xm) in curves.items():
        axs[0].plot(t, xq, color=COLORS[c], lw=0.8, label=c)
        axs[1].plot(t, xm, color=COLORS[c], lw=0.8, label=c)
    for ax, ttl in zip(axs, ("quiet", "mean over the seeds")):
        ax.axhline(15, color="k", lw=0.6), ax.set_xlim(5.8, 7.5), ax.set_title(ttl), ax.set_xlabel("t, s")
    axs[0].set_ylabel("x_LE, in"), axs[0].legend()
    return fig


def plot_disturbances(ax_fig, curves):
    fig, axs = ax_fig(1, len(DISTURBANCES), (15, 3.5))
    for ax, fam in zip(axs, DISTURBANCES):
        for c in CONTROLLERS:
            t, xm = curves[fam, c]
            ax.plot(t, moving_mean(xm, 100), color=COLORS[c], lw=0.8, label=c)
        ax.set_xlim(5, t[-1]), ax.set_title(fam), ax.set_xlabel("t, s")
    axs[0].set_ylabel("x_LE with − without the disturbance, in"), axs[0].legend()
    return fig


def plot_campaign(ax_fig, data):
    fig, ax = ax_fig(1, 1, (7, 4))
    bins = np.linspace(min(np.min(d["e_rms_meas_in"]) for d in data.values()) * 0.95,
                       max(np.max(d["e_rms_meas_in"]) for d in data.values()) * 1.05, 40)
    for c, d in data.items():
        ax.hist(d["e_rms_meas_in"], bins=bins, color=COLORS[c], alpha=0.6, label=c)
    ax.set_xlabel("e_RMS (x_Meas − x_Des), in"), ax.set_ylabel("runs"), ax.legend()
    return fig


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--stc", default=os.path.join(ROOT, "build", "default", "app", "stc"))
    ap.add_argument("--out", default=os.path.join(ROOT, "build", "default", "validation", "beyond"))
    ap.add_argument("--seeds", type=int, default=16)
    ap.add_argument("--runs", type=int, default=200, help="runs per campaign (the target: >= 200)")
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--only", default="")
    a = ap.parse_args()
    only = set(filter(None, a.only.split(",")))
    # The runs are cached in a folder keyed by what they depend on (the stc binary, the library's scenarios and
    # controller files, the template, the calibration): a rerun after any of them changes runs afresh.
    work = os.path.join(a.out, "runs-" + code_key(os.path.abspath(a.stc)))
    os.makedirs(work, exist_ok=True)
    run, rep, figs = Runner(os.path.abspath(a.stc), work, a.jobs), Report(), []
    rep.line("# Beyond the rig (validation/beyond/beyond_tables.py)")
    rep.line()
    if not only or "schedule" in only:
        section_schedule(run, rep, figs)
    if not only or "step" in only:
        section_step(run, rep, figs, a.seeds)
    if not only or "disturbances" in only:
        section_disturbances(run, rep, figs, max(4, a.seeds // 2))
    if not only or "campaign" in only:
        section_campaign(os.path.abspath(a.stc), work, rep, figs, a.runs)
    return finish(rep, figs, a.out, "beyond_tables.md")


if __name__ == "__main__":
    sys.exit(main())
