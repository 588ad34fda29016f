#!/usr/bin/python3
"""Fits the plant's calibration (the unsteadiness and, optionally, the static dispersion/friction parameters) to
the dissertation's statistics (validation/targets/fidelity.yaml, evaluated by validation/report/targets.py).

    /usr/bin/python3 validation/calibrate/calibrate.py --targets validation/targets/fidelity.yaml \\
        [--params unsteadiness.throat_sigma:0.001:0.01,unsteadiness.throat_tau_s:0.002:0.05,dispersion.nu0_m2_s:10:80]
        [--base data/plant_calibration.yaml] -o CALIBRATION.yaml [--json] [--seeds N] [--stc PATH] [--work DIR]
        [--max-evals N] [--ids a,b,...] [--calibrate-static PATH] [--no-final]

Each candidate is a calibration file: the base with the candidate's values. When a static parameter
(dispersion.*, friction.cf_ref) differs from the base, build/default/validation/calibrate_static refits the ramp
law with it first (its command line is the base's header, with the candidate's flags), and the unsteadiness
section is merged into what it wrote. STC_PLANT_CALIBRATION names the candidate for every `stc` run. The targets
with weight > 0 (or those of --ids) are evaluated over the fixed seeds (cheap ones first); the residual of
target i is (value − centre) / half-width of its tolerance (one-sided tolerances and orderings: 0 when they pass),
and the cost is Σ weight_i residual_i². At the end all targets are evaluated at the best point for the output's
`fidelity_residuals:` list (skip with --no-final).

Optimiser: bounded Nelder–Mead (scipy.optimize.minimize) on the parameters scaled to [0, 1] of their bounds,
starting from the base's values with a simplex of 20 % of each range. Why: with the seeds fixed the statistics
are deterministic, but they are not smooth — an unstart, a level crossing or a changed identification step make
them jump by more than a finite-difference step of a few % would see — so a gradient (least_squares) is easily
misled, while the direct search only compares costs. There are few parameters (1–4) and each evaluation is
cached, so its extra evaluations are affordable. --max-evals caps the evaluations (cached ones included); the
best point seen is kept.

Every evaluation is cached in WORK/evals.json keyed by the parameter values, the seeds, the target ids, the
base file's hash and the stc binary (size, mtime), and the run logs per calibration hash (targets.Evaluator), so a rerun resumes where it stopped.
Progress (evaluation number, parameters, cost) goes to stderr; --json prints a summary on stdout."""
import argparse
import hashlib
import json
import math
import os
import re
import shlex
import subprocess
import sys
import time

import numpy as np
import yaml

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
sys.path.insert(0, os.path.join(ROOT, "validation", "report"))
import common as C  # noqa: E402
import targets as T  # noqa: E402

UNSTEADY_DEFAULT = {"throat_sigma": 0.004, "throat_tau_s": 0.010, "p0_sigma": 0.0, "p0_tau_s": 0.05}
BOUNDS = {  # default bounds of each key (the scenario schema's limits, narrowed to plausible values)
    "unsteadiness.throat_sigma": (0.001, 0.01), "unsteadiness.throat_tau_s": (0.002, 0.05),
    "unsteadiness.p0_sigma": (0.0, 0.01), "unsteadiness.p0_tau_s": (0.005, 0.5),
    "dispersion.nu0_m2_s": (10.0, 120.0), "dispersion.mach_switch": (0.6, 0.9), "dispersion.mach_width": (0.05, 0.4),
    "friction.cf_ref": (0.0015, 0.0035),
    "transducers.wall_interaction_length_in": (0.0, 1.5),
}
TRANSDUCERS_DEFAULT = {"wall_interaction_length_in": 0.0}
STATIC_FLAGS = {"friction.cf_ref": "--cf-ref", "dispersion.nu0_m2_s": "--nu0", "dispersion.mach_switch": "--mach-switch",
                "dispersion.mach_width": "--mach-width"}
DEFAULT_PARAMS = "unsteadiness.throat_sigma,unsteadiness.throat_tau_s"


def usage(message):
    """A bad argument: one line on stderr, exit code 2 (the stc convention), nothing run."""
    print(message, file=sys.stderr)
    sys.exit(2)


def parse_params(spec):
    out = []
    for item in filter(None, spec.split(",")):
        parts = item.split(":")
        key = parts[0]
        if key.split(".")[0] not in ("unsteadiness", "dispersion", "friction", "transducers") or len(key.split(".")) != 2:
            usage(f"calibrate: --params {key}: expected unsteadiness.*, dispersion.*, friction.cf_ref or "
                  "transducers.wall_interaction_length_in")
        if key.split(".")[0] == "friction" and key != "friction.cf_ref":
            usage(f"calibrate: --params {key}: of friction only cf_ref is refitted by calibrate_static")
        try:
            if len(parts) == 3:
                lo, hi = float(parts[1]), float(parts[2])
            elif key in BOUNDS and len(parts) == 1:
                lo, hi = BOUNDS[key]
            else:
                usage(f"calibrate: --params {item}: give KEY:LO:HI (no default bounds for {key})")
        except ValueError:
            usage(f"calibrate: --params {item}: LO and HI must be numbers")
        if not (math.isfinite(lo) and math.isfinite(hi) and lo < hi):
            usage(f"calibrate: --params {item}: expected finite LO < HI")
        out.append((key, lo, hi))
    return out


def base_value(base, key):
    sec, name = key.split(".")
    if sec == "unsteadiness":
        return float((base.get("unsteadiness") or {}).get(name, UNSTEADY_DEFAULT[name]))
    if sec == "transducers":
        return float((base.get("transducers") or {}).get(name, TRANSDUCERS_DEFAULT[name]))
    return float(base[sec][name])


def top_level_blocks(text):
    """[(key or None, text)] of a YAML file's top-level blocks (comments stay with what follows them)."""
    blocks, cur, key = [], [], None
    for line in text.splitlines(keepends=True):
        m = re.match(r"^([A-Za-z_]\w*):", line)
        if m:
            blocks.append((key, "".join(cur)))
            cur, key = [], m.group(1)
        cur.append(line)
    blocks.append((key, "".join(cur)))
    return blocks


def with_sections(text, sections, drop=("fidelity_residuals",)):
    """TEXT with each top-level section of SECTIONS {key: block text} replaced in place (or inserted before
    `residuals:`, else appended) and DROP's sections removed."""
    blocks = top_level_blocks(text)
    out, done = [], set()
    for key, body in blocks:
        if key in drop:
            continue
        if key in sections:
            # a block's trailing comment lines belong to the next block: keep them
            lines = body.splitlines(keepends=True)
            tail = []
            while lines and lines[-1].startswith("#"):
                tail.insert(0, lines.pop())
            out.append(sections[key] + "".join(tail))
            done.add(key)
            continue
        if key == "residuals":
            lead = [k for k in sections if k not in done and k not in ("fidelity_residuals",)]
            # the comment block before `residuals:` is part of the previous block's text; insert before it
            prev = out.pop() if out else ""
            plines = prev.splitlines(keepends=True)
            tail = []
            while plines and plines[-1].startswith("#"):
                tail.insert(0, plines.pop())
            out.append("".join(plines) + "".join(sections[k] for k in lead) + "".join(tail))
            done.update(lead)
        out.append(body)
    text = "".join(out)
    for key in sections:
        if key not in done:
            text = text.rstrip("\n") + "\n" + sections[key]
    return text


def unsteadiness_block(u):
    return "unsteadiness:\n" + "".join(f"  {k}: {u[k]:.6g}\n" for k in UNSTEADY_DEFAULT)


def transducers_block(t):
    return "transducers:\n" + "".join(f"  {k}: {t[k]:.6g}\n" for k in TRANSDUCERS_DEFAULT)


def static_command(base_text, static_vals, exe, out):
    """The base's calibrate_static command line (its header's second line) with the candidate's static flags."""
    m = re.search(r"^#\s*(\S*calibrate_static\b.*)$", base_text, flags=re.M)
    args = shlex.split(m.group(1))[1:] if m else []
    for key, v in static_vals.items():
        flag = STATIC_FLAGS[key]
        if flag in args:
            args[args.index(flag) + 1] = f"{v:.6g}"
        else:
            args += [flag, f"{v:.6g}"]
    if "-o" in args:
        i = args.index("-o")
        del args[i:i + 2]
    return [exe] + args + ["-o", out]


class Problem:
    def __init__(self, a):
        self.a = a
        self.params = parse_params(a.params)
        self.base_path = os.path.abspath(a.base)
        self.base_text = open(self.base_path).read()
        self.base = yaml.safe_load(self.base_text)
        self.base_hash = hashlib.sha1(self.base_text.encode()).hexdigest()[:12]
        self.work = os.path.abspath(a.work)
        os.makedirs(os.path.join(self.work, "candidates"), exist_ok=True)
        self.ev = T.Evaluator(a.stc, os.path.join(self.work, "runs"), a.jobs)
        self.all_targets = T.load(a.targets)
        ids = set(filter(None, a.ids.split(","))) if a.ids else None
        self.fit = [t for t in self.all_targets if (t["id"] in ids if ids else t["weight"] > 0)]
        if ids and len(self.fit) != len(ids):
            usage(f"calibrate: --ids: unknown {sorted(ids - {t['id'] for t in self.fit})}")
        if not self.fit:
            usage("calibrate: no target to fit (weight > 0 or --ids)")
        self.seeds = list(range(a.seeds))
        self.cache_path = os.path.join(self.work, "evals.json")
        self.cache = json.load(open(self.cache_path)) if os.path.exists(self.cache_path) else {}
        self.n_evals, self.best, self.t_first = 0, None, None

    def values(self, z):
        return {k: lo + float(np.clip(zi, 0.0, 1.0)) * (hi - lo) for (k, lo, hi), zi in zip(self.params, z)}

    def start(self):
        return np.array([np.clip((base_value(self.base, k) - lo) / (hi - lo), 0.0, 1.0) for k, lo, hi in self.params])

    def candidate(self, vals):
        """Writes the candidate's calibration file → path (reused when it exists)."""
        tag = hashlib.sha1((self.base_hash + json.dumps(vals, sort_keys=True)).encode()).hexdigest()[:12]
        path = os.path.join(self.work, "candidates", f"cal-{tag}.yaml")
        if os.path.exists(path):
            return path
        static = {k: v for k, v in vals.items() if k in STATIC_FLAGS and not math.isclose(v, base_value(self.base, k),
                                                                                          rel_tol=1e-9)}
        text = self.base_text
        if static:
            tmp = path + ".static.yaml"
            cmd = static_command(self.base_text, static, self.a.calibrate_static, tmp)
            t0 = time.time()
            p = subprocess.run(cmd, capture_output=True, text=True, cwd=ROOT)
            if p.returncode != 0:
                raise RuntimeError(f"calibrate_static: rc {p.returncode}: {p.stderr.strip()[-400:]}")
            print(f"  calibrate_static {' '.join(cmd[1:])} ({time.time() - t0:.0f} s)", file=sys.stderr)
            text = open(tmp).read()
            os.unlink(tmp)
        u = dict(UNSTEADY_DEFAULT)
        u.update({k: float(v) for k, v in (self.base.get("unsteadiness") or {}).items()})
        u.update({k.split(".")[1]: v for k, v in vals.items() if k.startswith("unsteadiness.")})
        tr = dict(TRANSDUCERS_DEFAULT)
        tr.update({k: float(v) for k, v in (self.base.get("transducers") or {}).items()})
        tr.update({k.split(".")[1]: v for k, v in vals.items() if k.startswith("transducers.")})
        text = with_sections(text, {"unsteadiness": unsteadiness_block(u), "transducers": transducers_block(tr)})
        with open(path + ".part", "w") as f:
            f.write(text)
        os.replace(path + ".part", path)
        return path

    def evaluate(self, vals, targets):
        path = self.candidate(vals)
        os.environ["STC_PLANT_CALIBRATION"] = path
        return T.evaluate(targets, self.ev, self.seeds), path

    def key(self, vals, targets):
        st = os.stat(self.a.stc)
        return json.dumps({"p": {k: f"{v:.6g}" for k, v in sorted(vals.items())}, "seeds": self.seeds,
                           "ids": sorted(t["id"] for t in targets), "base": self.base_hash,
                           "stc": f"{st.st_size}:{st.st_mtime_ns}"}, sort_keys=True)

    def cost(self, rows):
        w = {t["id"]: (t["weight"] if t["weight"] > 0 else 1.0) for t in self.fit}
        r = [math.sqrt(w[row["id"]]) * row["residual"] for row in rows]
        r = [x if math.isfinite(x) else 1e3 for x in r]
        return float(np.sum(np.square(r)))

    def objective(self, z):
        if self.n_evals >= self.a.max_evals:
            raise StopIteration
        vals = self.values(z)
        self.n_evals += 1
        key = self.key(vals, self.fit)
        t0 = time.time()
        cached = key in self.cache
        if not cached:
            rows, _ = self.evaluate(vals, self.fit)
            self.cache[key] = {"params": vals, "cost": self.cost(rows), "rows": rows, "wall_s": time.time() - t0}
            with open(self.cache_path + ".part", "w") as f:
                json.dump(self.cache, f, indent=1)
            os.replace(self.cache_path + ".part", self.cache_path)
            if self.t_first is None:
                self.t_first = time.time() - t0
        c = self.cache[key]["cost"]
        if self.best is None or c < self.best[1]:
            self.best = (vals, c)
        print(f"eval {self.n_evals}: " + " ".join(f"{k.split('.')[1]}={v:.5g}" for k, v in vals.items())
              + f" cost={c:.4g}" + (" (cached)" if cached else f" ({time.time() - t0:.0f} s)"), file=sys.stderr)
        return c


def git_revision():
    try:
        rev = subprocess.run(["git", "rev-parse", "--short=12", "HEAD"], capture_output=True, text=True, cwd=ROOT).stdout.strip()
        dirty = subprocess.run(["git", "status", "--porcelain", "--untracked-files=no"], capture_output=True, text=True,
                               cwd=ROOT).stdout.strip()
        return rev + ("-dirty" if dirty else "")
    except OSError:
        return "unknown"


def residuals_block(rows):
    def num(v):
        if isinstance(v, list):
            return "[" + ", ".join(num(x) for x in v) + "]"
        return "null" if v is None or (isinstance(v, float) and not math.isfinite(v)) else f"{v:.6g}"
    lines = ["# Each target of the fit's targets file at the fitted values (validation/calibrate/calibrate.py):",
             "# value = mean over the seeds; pass = within the tolerance.", "fidelity_residuals:"]
    for r in rows:
        lines.append(f"  - {{id: {json.dumps(r['id'])}, published: {num(r['published'])}, value: {num(r['value'])}, "
                     f"tolerance: {json.dumps(r['tolerance_text'], ensure_ascii=False)}, residual: {num(r['residual'])}, "
                     f"fidelity: {'true' if r['fidelity'] else 'false'}, pass: {'true' if r['pass'] else 'false'}}}")
    return "\n".join(lines) + "\n"


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--targets", default=T.DEFAULT_TARGETS)
    ap.add_argument("--params", default=DEFAULT_PARAMS, help="comma list of KEY[:LO:HI]")
    ap.add_argument("--base", default=os.path.join(ROOT, "data", "plant_calibration.yaml"))
    ap.add_argument("-o", "--out", required=True)
    ap.add_argument("--json", action="store_true")
    ap.add_argument("--seeds", type=int, default=1)
    ap.add_argument("--stc", default=C.DEFAULT_STC)
    ap.add_argument("--calibrate-static", default=os.path.join(ROOT, "build", "default", "validation", "calibrate_static"))
    ap.add_argument("--work", default=os.path.join(ROOT, "build", "default", "validation", "calibrate"))
    ap.add_argument("--max-evals", type=int, default=40)
    ap.add_argument("--ids", default="", help="fit these targets (weight 1 where theirs is 0), not the weight > 0 ones")
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--no-final", action="store_true", help="skip the evaluation of all targets at the best point")
    a = ap.parse_args()
    a.stc = os.path.abspath(a.stc)
    a.calibrate_static = os.path.abspath(a.calibrate_static)
    def shown(x):  # paths inside the repository as the repository-relative paths a user types
        ax = os.path.abspath(x)
        return os.path.relpath(ax, ROOT) if os.path.exists(ax) and ax.startswith(ROOT + os.sep) else x
    cmdline = " ".join(shlex.quote(shown(x)) for x in [sys.argv[0]] + sys.argv[1:])
    prob = Problem(a)
    t0 = time.time()
    print(f"calibrate: {len(prob.params)} parameters, {len(prob.fit)} targets ({', '.join(t['id'] for t in prob.fit)}), "
          f"seeds {prob.seeds}, at most {a.max_evals} evaluations", file=sys.stderr)
    from scipy.optimize import minimize
    z0 = prob.start()
    n = len(z0)
    simplex = [z0] + [np.clip(z0 + 0.2 * np.eye(n)[i] * (1 if z0[i] <= 0.8 else -1), 0, 1) for i in range(n)]
    status = "converged"
    try:
        res = minimize(prob.objective, z0, method="Nelder-Mead", bounds=[(0.0, 1.0)] * n,
                       options={"initial_simplex": np.array(simplex), "xatol": 0.01, "fatol": 1e-3,
                                "maxfev": a.max_evals})
        if not res.success:
            status = res.message
    except StopIteration:
        status = f"stopped at --max-evals {a.max_evals}"
    best_vals, best_cost = prob.best
    print(f"calibrate: best cost {best_cost:.4g} at " + ", ".join(f"{k} {v:.5g}" for k, v in best_vals.items())
          + f" ({status}; {prob.n_evals} evaluations, {time.time() - t0:.0f} s)", file=sys.stderr)

    path = prob.candidate(best_vals)
    text = open(path).read()
    rows, t_final = [], None
    if not a.no_final:
        t1 = time.time()
        rows, _ = prob.evaluate(best_vals, prob.all_targets)
        t_final = time.time() - t1
        print(f"calibrate: all {len(rows)} targets evaluated in {t_final:.0f} s; "
              f"{sum(r['pass'] for r in rows)} pass", file=sys.stderr)
    else:
        rows = prob.cache[prob.key(best_vals, prob.fit)]["rows"]
    head = (f"# Fitted by validation/calibrate/calibrate.py (revision {git_revision()}), cost {best_cost:.4g}:\n"
            f"# {cmdline}\n# fitted: " + ", ".join(f"{k} = {v:.6g}" for k, v in best_vals.items())
            + f"; targets fitted: {', '.join(t['id'] for t in prob.fit)}; seeds {len(prob.seeds)}.\n")
    text = head + with_sections(text, {}).rstrip("\n") + "\n" + residuals_block(rows)
    with open(a.out, "w") as f:
        f.write(text)
    print(f"calibrate: wrote {a.out}", file=sys.stderr)
    if a.json:
        print(json.dumps({"output": os.path.abspath(a.out), "params": best_vals, "cost": best_cost, "status": str(status),
                          "evaluations": prob.n_evals, "wall_s": time.time() - t0, "first_eval_s": prob.t_first,
                          "final_eval_s": t_final, "fit_ids": [t["id"] for t in prob.fit],
                          "rows": [{k: r[k] for k in ("id", "published", "value", "spread", "tolerance_text", "residual",
                                                      "fidelity", "pass")} for r in rows]}, indent=1))
    return 0


if __name__ == "__main__":
    sys.exit(main())
