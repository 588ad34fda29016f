#!/usr/bin/python3
"""The dissertation's statistics as fidelity targets (validation/targets/fidelity.yaml), evaluated on the plant
with the report's own code (ch4_tables, ch5_tables, calibration, validation/control_tables), over one or more
seeds, and judged against each target's tolerance.

    /usr/bin/python3 validation/report/targets.py [--targets FILE] [--stc STC] [--seeds N] [--ids a,b] [--json]

API (make_report.py and validation/calibrate/calibrate.py use it):
    targets = load(path)                       → list of target dicts (the file's `targets:` list, checked)
    ev = Evaluator(stc, work, jobs=2)          → run cache: WORK/cache/<calibration+binary hash>/s<k>/
    rows = evaluate(targets, ev, seeds=[0, 1]) → one row per target (the targets' order):
        {id, quantity, source, statistic, published, tolerance, tolerance_text, fidelity, weight,
         value (mean over seeds; a list for `ordered`), spread (std over seeds, 0 for one seed),
         per_seed (list), pass (bool, judged on the mean), residual ((value − centre) / half-width; one-sided
         tolerances and orderings: 0 when they pass), seeds}
    judge(value, published, tolerance) → (pass, residual, tolerance_text)   (pure; tested by test_targets.py)
    verdict_markdown(rows) → the report's "Fidelity verdict" table
Seed k = 0 is the scenario as shipped; k ≥ 1 rewrites its `seed:` to seed + 1000 k. Run logs are cached per
(family, seed, calibration file hash, stc binary), so a second evaluation with the same calibration reruns nothing.
The calibration is the one `stc` reads: $STC_PLANT_CALIBRATION, else data/plant_calibration.yaml."""
import argparse
import json
import math
import os
import sys
import time
from concurrent.futures import ThreadPoolExecutor

import numpy as np
import yaml

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
sys.path.insert(0, os.path.dirname(HERE))
import common as C  # noqa: E402

DEFAULT_TARGETS = os.path.join(C.ROOT, "validation", "targets", "fidelity.yaml")
TOLERANCE_KINDS = ("rel", "abs", "range", "max", "min", "ordered")


# Tolerances ---------------------------------------------------------------------------------------------------
def interval(published, tol):
    """The acceptance interval [lo, hi] of a scalar tolerance (None for orderings); ±inf for one-sided ones."""
    if "range" in tol:
        lo, hi = tol["range"]
        return float(lo), float(hi)
    if "max" in tol:
        return -math.inf, float(tol["max"])
    if "min" in tol:
        return float(tol["min"]), math.inf
    lo, hi = (published, published) if np.isscalar(published) else published
    lo, hi = float(lo), float(hi)
    if "rel" in tol:
        r = float(tol["rel"])
        return lo - r * abs(lo), hi + r * abs(hi)
    if "abs" in tol:
        a = float(tol["abs"])
        return lo - a, hi + a
    return None


def tolerance_text(published, tol):
    if "ordered" in tol:
        return "increasing" if tol["ordered"] in (True, "increasing") else "decreasing"
    lo, hi = interval(published, tol)
    if "max" in tol:
        return f"≤ {hi:g}"
    if "min" in tol:
        return f"≥ {lo:g}"
    kind = next(k for k in ("rel", "abs", "range") if k in tol)
    head = {"rel": lambda: f"±{100 * float(tol['rel']):g} %", "abs": lambda: f"±{float(tol['abs']):g}",
            "range": lambda: "in"}[kind]()
    return f"{head} [{lo:.3g}, {hi:.3g}]"


def judge(value, published, tol):
    """(pass, residual, text) of VALUE against TOL. Two-sided: residual = (value − centre) / half-width, so |r| ≤ 1
    passes. One-sided (max/min): 0 when it passes, else the excess over |bound| (1 when the bound is 0). Ordered
    (value a list): 0 when strictly ordered, else 1 + the summed violations over the mean |value|."""
    text = tolerance_text(published, tol)
    if "ordered" in tol:
        v = np.asarray(value, float)
        if tol["ordered"] not in (True, "increasing"):
            v = -v
        if not np.all(np.isfinite(v)):
            return False, math.inf, text
        viol = np.maximum(0.0, v[:-1] - v[1:] + 0.0)
        ok = bool(np.all(np.diff(v) > 0))
        scale = max(float(np.mean(np.abs(v))), 1e-12)
        return ok, 0.0 if ok else 1.0 + float(np.sum(viol)) / scale, text
    value = float(value)
    if not math.isfinite(value):
        return False, math.inf, text
    lo, hi = interval(published, tol)
    ok = lo <= value <= hi
    if math.isinf(lo) or math.isinf(hi):
        bound = hi if math.isinf(lo) else lo
        excess = value - hi if math.isinf(lo) else lo - value
        return ok, 0.0 if ok else excess / (abs(bound) if bound != 0 else 1.0), text
    half = (hi - lo) / 2.0
    centre = (hi + lo) / 2.0
    return ok, (value - centre) / half if half > 0 else (0.0 if value == centre else math.inf), text


# The targets file ---------------------------------------------------------------------------------------------
def load(path=DEFAULT_TARGETS):
    with open(path) as f:
        doc = yaml.safe_load(f)
    targets = doc["targets"] if isinstance(doc, dict) else doc
    seen = set()
    for t in targets:
        for key in ("id", "quantity", "source", "statistic", "published", "tolerance"):
            if key not in t:
                raise ValueError(f"{path}: target {t.get('id', '?')}: no `{key}`")
        if t["id"] in seen:
            raise ValueError(f"{path}: duplicate id {t['id']}")
        seen.add(t["id"])
        if t["statistic"] not in STATISTICS:
            raise ValueError(f"{path}: {t['id']}: unknown statistic {t['statistic']} (known: {', '.join(STATISTICS)})")
        tol = t["tolerance"]
        if not isinstance(tol, dict) or len([k for k in tol if k in TOLERANCE_KINDS]) != 1:
            raise ValueError(f"{path}: {t['id']}: tolerance must be one of {', '.join(TOLERANCE_KINDS)}")
        t.setdefault("args", {})
        t.setdefault("fidelity", True)
        t.setdefault("weight", 0.0)
        t.setdefault("scenarios", [])
    return targets


# Statistics: each (cost, needs(args) → [(kind, family, quiet)], fn(ev, k, args) → value, seeded) ---------------
def _ch4():
    import ch4_tables
    return ch4_tables


def _ch5():
    import ch5_tables
    return ch5_tables


def _ctl():
    import control_tables
    return control_tables


def _cal():
    import calibration
    return calibration


def _ctl_log(ev, k, fam, quiet=False):
    return _ctl().Log(ev.runner(k).run(fam, quiet=quiet))


def _disturbance_failures(ev, k, args):
    ct = _ctl()
    fails = 0
    for on_f, off_f in ct.HOLE_PAIRS + [("fig6.17-on", "fig6.17-off")]:
        _, checks, _, _ = ct.disturbance_pair(ev.runner(k), on_f, off_f)
        fails += sum(not ok for ok, _ in checks)
    return fails


def _sweep(ev, k):
    c5 = _ch5()
    return c5.sweep_p_bp(ev.ctx(k))


DIST_FAMS = [f for pair in [("6.17", "6.18"), ("6.19", "6.20"), ("6.21", "6.22"), ("6.23", "6.24"),
                            ("fig6.17-on", "fig6.17-off")] for f in pair]

STATISTICS = {
    "open_loop_std": (0, lambda a: [("ctx", a["run"], False)],
                      lambda ev, k, a: _ch4().open_loop_stats(ev.ctx(k), a["run"])["std_in"], True),
    "open_loop_window_range": (0, lambda a: [("ctx", a["run"], False)],
                               lambda ev, k, a: _ch4().open_loop_stats(ev.ctx(k), a["run"])["median_range_in"], True),
    "static_map_rms": (0, lambda a: [],
                       lambda ev, k, a: _cal().static_map(ev.ctx(0), a["equation"])["rms_branch"], False),
    "quiet_overshoot_pct": (1, lambda a: [("runner", a["run"], True)],
                            lambda ev, k, a: _ctl().quiet_step(ev.runner(k), a["run"])[0], True),
    "quiet_overshoots": (1, lambda a: [("runner", r, True) for r in a["runs"]],
                         lambda ev, k, a: [_ctl().quiet_step(ev.runner(k), r)[0] for r in a["runs"]], True),
    "meas_optic_e_rms": (1, lambda a: [("runner", a["run"], False)],
                         lambda ev, k, a: _ctl().meas_vs_optic(_ctl_log(ev, k, a["run"]))[2], True),
    "schedule_e_rms": (1, lambda a: [("runner", a["run"], False)],
                       lambda ev, k, a: _ctl().schedule_stats(_ctl_log(ev, k, a["run"]))["e_rms"], True),
    "schedule_unstarts": (1, lambda a: [("runner", a["run"], False)],
                          lambda ev, k, a: _ctl().schedule_stats(_ctl_log(ev, k, a["run"]))["unstarts"], True),
    "disturbance_failures": (2, lambda a: [("runner", f, False) for f in DIST_FAMS], _disturbance_failures, True),
    "le_method_e_rms": (2, lambda a: [("ctx", f, False) for f in [a["run"]] + (
                            _ch4().STATIC_RUNS if a["method"] in _ch4().CORRELATION_METHODS else [])],
                        lambda ev, k, a: _ch4().method_scores(ev.ctx(k), a["run"],
                                                              a["method"])[f"{a['method']}_e_rms_in"], True),
    "arx_sim_e_rms": (3, lambda a: [("ctx", "4.10", False), ("ctx", "4.11", False)],
                      lambda ev, k, a: float(_ch5().arx_grid(_sweep(ev, k))[a["na"] - 1, a["nb"] - 1]), True),
    "arx_sim_e_rms_min": (3, lambda a: [("ctx", "4.10", False), ("ctx", "4.11", False)],
                          lambda ev, k, a: float(np.nanmin(_ch5().arx_grid(_sweep(ev, k)))), True),
    "arx_sim_e_rms_max": (3, lambda a: [("ctx", "4.10", False), ("ctx", "4.11", False)],
                          lambda ev, k, a: float(np.nanmax(_ch5().arx_grid(_sweep(ev, k)))), True),
    "continuous_pole": (3, lambda a: [("ctx", "4.10", False), ("ctx", "4.11", False)],
                        lambda ev, k, a: float(_sweep(ev, k)["continuous"][a["model"] - 1]["pole_per_s"]), True),
    "continuous_e_rms_model3_vs_others": (
        3, lambda a: [("ctx", "4.10", False), ("ctx", "4.11", False)],
        lambda ev, k, a: [float(_sweep(ev, k)["continuous"][2]["e_rms"]),
                          float(min(c["e_rms"] for c in _sweep(ev, k)["continuous"][:2]))], True),
    "phi_free_run_e_rms": (4, lambda a: [("ctx", f, False) for f in _ch5().EST[_ch5().VAL_BAND[a["run"]]] + [a["run"]]],
                           lambda ev, k, a: float(_ch5().phi_free_run(ev.ctx(k), a["run"])["validation_simulation_e_rms"]),
                           True),
}


class Evaluator:
    """The stc binary, a work folder and the per-(calibration, binary, seed) contexts: ctx(k) for the Ch IV/V
    code (common.Ctx), runner(k) for the Ch VI code (control_tables.Runner with its cache on)."""

    def __init__(self, stc=C.DEFAULT_STC, work=None, jobs=2, out=None):
        self.out = out  # the shipped seed's figure folder (the report's); else under the cache folder
        self.stc = os.path.abspath(stc)
        self.work = os.path.abspath(work or os.path.join(C.DEFAULT_WORK, "targets"))
        self.jobs = jobs
        self._ctx, self._runner = {}, {}

    def begin(self):
        """Fixes the cache key (calibration + binary) for one evaluation, so a rebuild of the binary during it
        does not split its logs between two folders."""
        self.key = C.cache_key(self.stc)

    def folder(self, k):
        if getattr(self, "key", None) is None:
            self.begin()
        return os.path.join(self.work, "cache", self.key, f"s{k}")

    def ctx(self, k):
        f = self.folder(k)
        if f not in self._ctx:
            out = self.out if self.out and k == 0 else os.path.join(f, "out")
            self._ctx[f] = C.Ctx(self.stc, out, self.jobs, work=f, seed_k=k)
        return self._ctx[f]

    def runner(self, k):
        f = self.folder(k)
        if f not in self._runner:
            self._runner[f] = _ctl().Runner(self.stc, os.path.join(f, "control"), seed_k=k, cache=True)
        return self._runner[f]

    def prefetch(self, needs, k):
        """Runs the scenarios the statistics need (ctx and runner logs) in parallel, jobs at a time."""
        self.ctx(k), self.runner(k)  # created here, not in the threads
        ctx_fams = list(dict.fromkeys(f for kind, f, _ in needs if kind == "ctx"))
        ctl = list(dict.fromkeys((f, q) for kind, f, q in needs if kind == "runner"))
        jobs = [lambda f=f: self.ctx(k).run([f]) for f in ctx_fams]
        jobs += [lambda f=f, q=q: self.runner(k).run(f, quiet=q) for f, q in ctl]
        with ThreadPoolExecutor(max_workers=max(1, self.jobs)) as ex:
            list(ex.map(lambda j: j(), jobs))


def evaluate(targets, ev, seeds=(0,), progress=None):
    """Evaluates every target over SEEDS (cheap statistics first) → rows in the targets' order (see the module
    docstring). PROGRESS: optional callable(str) for one line per target."""
    seeds = list(seeds)
    ev.begin()
    for k in seeds:
        needs = [n for t in targets for n in STATISTICS[t["statistic"]][1](t["args"])
                 if STATISTICS[t["statistic"]][3] or k == seeds[0]]
        ev.prefetch(needs, k)
    values = {}
    for t in sorted(targets, key=lambda t: STATISTICS[t["statistic"]][0]):
        cost, _, fn, seeded = STATISTICS[t["statistic"]]
        t0 = time.time()
        per = []
        for k in (seeds if seeded else seeds[:1]):
            try:
                v = fn(ev, k, t["args"])
            except Exception as e:  # a failed statistic fails its target, not the evaluation
                print(f"targets: {t['id']} (seed {k}): {type(e).__name__}: {e}", file=sys.stderr)
                v = math.nan
            per.append(v if isinstance(v, list) else float(v))
        values[t["id"]] = per
        if progress:
            progress(f"{t['id']}: {per} ({time.time() - t0:.1f} s)")
    rows = []
    for t in targets:
        per = values[t["id"]]
        arr = np.asarray(per, float)
        mean = arr.mean(axis=0)
        spread = arr.std(axis=0) if len(per) > 1 else np.zeros_like(mean)
        value = mean.tolist() if arr.ndim > 1 else float(mean)
        ok, res, text = judge(value, t["published"], t["tolerance"])
        rows.append({"id": t["id"], "quantity": t["quantity"], "source": t["source"], "statistic": t["statistic"],
                     "published": t["published"], "tolerance": t["tolerance"], "tolerance_text": text,
                     "fidelity": bool(t["fidelity"]), "weight": float(t["weight"]), "value": value,
                     "spread": spread.tolist() if arr.ndim > 1 else float(spread), "per_seed": per,
                     "pass": bool(ok), "residual": float(res), "seeds": len(per)})
    return rows


def fmt_value(v, spread=None, nd=3):
    if isinstance(v, list):
        return ", ".join(f"{x:#.{nd}g}" for x in v) if spread is None else \
            ", ".join(f"{x:#.{nd}g} ± {s:.2g}" for x, s in zip(v, spread))
    if v is None or not math.isfinite(v):
        return "—"
    return f"{v:#.{nd}g}" if spread is None else f"{v:#.{nd}g} ± {spread:.2g}"


def fmt_published(p, tol=None):
    if isinstance(p, list):
        ordered = tol is not None and "ordered" in tol
        return ", ".join(f"{x:g}" for x in p) if ordered or len(p) != 2 else "–".join(f"{x:g}" for x in p)
    return f"{p:g}"


def verdict_markdown(rows):
    """The "Fidelity verdict" section: every target with its tolerance, ours (mean ± std over the seeds) and its
    verdict; failing non-fidelity rows read "fail (info)"."""
    n = max((r["seeds"] for r in rows), default=1)
    fails = [r["id"] for r in rows if r["fidelity"] and not r["pass"]]
    out = ["## Fidelity verdict\n",
           f"The targets of `validation/targets/fidelity.yaml` evaluated on the plant (`validation/report/targets.py`, "
           f"the same code as the tables below), over {n} seed{'s' if n > 1 else ''} (mean ± std over the seeds). "
           "A FAIL of a fidelity row fails `make validate`; rows marked (info) do not. "
           f"**{'PASS' if not fails else 'FAIL'}**: {sum(r['pass'] for r in rows)} of {len(rows)} rows pass"
           + (f"; failing fidelity rows: {', '.join(fails)}." if fails else ".") + "\n",
           "| id | quantity | source | published | tolerance | ours | verdict |", "|---|---|---|---|---|---|---|"]
    for r in rows:
        spread = r["spread"] if r["seeds"] > 1 else None
        verdict = ("PASS" if r["pass"] else "FAIL") if r["fidelity"] else ("pass (info)" if r["pass"] else "fail (info)")
        out.append(f"| {r['id']} | {r['quantity']} | {r['source']} | {fmt_published(r['published'], r.get('tolerance'))} | "
                   f"{r['tolerance_text']} | {fmt_value(r['value'], spread)} | {verdict} |")
    return "\n".join(out) + "\n"


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--targets", default=DEFAULT_TARGETS)
    ap.add_argument("--stc", default=C.DEFAULT_STC)
    ap.add_argument("--work", default=None, help="run cache (default build/default/validation/report/targets)")
    ap.add_argument("--seeds", type=int, default=1, help="1: the shipped seeds; N: also N − 1 extra seeds")
    ap.add_argument("--ids", default="", help="comma list: only these targets")
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--json", action="store_true")
    a = ap.parse_args()
    targets = load(a.targets)
    if a.ids:
        ids = a.ids.split(",")
        targets = [t for t in targets if t["id"] in ids]
    t0 = time.time()
    rows = evaluate(targets, Evaluator(a.stc, a.work, a.jobs), range(a.seeds),
                    progress=lambda s: print(s, file=sys.stderr))
    print(f"evaluated {len(rows)} targets in {time.time() - t0:.0f} s", file=sys.stderr)
    print(json.dumps(rows, indent=1) if a.json else verdict_markdown(rows))
    fails = [r["id"] for r in rows if r["fidelity"] and not r["pass"]]
    if fails:
        print("fidelity FAIL: " + ", ".join(fails), file=sys.stderr)
    return 1 if fails else 0


if __name__ == "__main__":
    sys.exit(main())
