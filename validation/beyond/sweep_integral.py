#!/usr/bin/python3
"""The integral's weight q_i of a beyond-the-rig controller against the two tables it trades between: the x_Des
schedule (runs 6.10-6.12, no disturbance: every bit of integral action adds low-frequency noise) and the
disturbance runs (6.17-6.23, Fig 6.17: the integral, with the filter's slow disturbance, is what removes the hole's
and the P0 decrease's offsets). docs/results/beyond-the-rig.md, "The integral's weight".

    validation/beyond/sweep_integral.py [--base beyond_lqg_template.yaml] [--q-i 1e-4,3e-5,1e-5,3e-6]
                                        [--stc build/default/app/stc] [--out DIR] [--seeds 8]

Each q_i is the base file with only that weight changed (the gains are designed when the file loads). The runs use
seeds other than beyond_tables.py's (schedule 9100+, disturbances 9700+): this is a tuning, and the tables'
seeds stay the judges. Writes DIR/sweep_integral.md (default build/default/validation/beyond).
"""
import argparse
import os
import re
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
sys.path.insert(0, os.path.dirname(HERE))
import beyond_tables as B  # noqa: E402
from control_tables import Report  # noqa: E402


def variant(base_text, q_i, folder):
    text, n = re.subn(r"(weights: \{q_x: [0-9.e+-]+, q_i: )[0-9.e+-]+", lambda m: m.group(1) + repr(q_i), base_text)
    assert n == 1, "the base file has no single `weights: {q_x: ..., q_i: ...}`"
    path = os.path.join(folder, f"q_i-{q_i:g}.yaml")
    with open(path, "w") as f:
        f.write(text)
    return path


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--base", default="beyond_lqg_template.yaml", help="a file of scenarios/library/controllers/")
    ap.add_argument("--q-i", default="1e-4,3e-5,1e-5,3e-6")
    ap.add_argument("--stc", default=os.path.join(B.ROOT, "build", "default", "app", "stc"))
    ap.add_argument("--out", default=os.path.join(B.ROOT, "build", "default", "validation", "beyond"))
    ap.add_argument("--seeds", type=int, default=8)
    ap.add_argument("--jobs", type=int, default=2)
    a = ap.parse_args()
    base_text = open(os.path.join(B.LIB, "controllers", a.base)).read()
    stc = os.path.abspath(a.stc)
    work = os.path.join(a.out, "sweep-" + B.code_key(stc))
    folder = os.path.join(work, "controllers")
    os.makedirs(folder, exist_ok=True)
    names = {f"q_i {q:g}": variant(base_text, q, folder) for q in map(float, a.q_i.split(","))}
    B.CONTROLLERS = {"rig": None, **names}
    B.NEW = tuple(names)
    B.USES_TEMPLATE = B.NEW if "estimator: template" in base_text else ()
    B.GOVERNED = B.NEW if re.search(r"governor: \{enabled: true", base_text) else ()
    B.SCHEDULE_SEEDS = a.seeds
    B.SCHEDULE_SEED0, B.DISTURBANCE_SEED0 = 9100, 9700
    run, rep = B.Runner(stc, work, a.jobs), Report()
    sched = B.section_schedule(run, rep, [])
    dist = B.section_disturbances(run, rep, [], a.seeds)
    out = Report()
    out.line(f"# The integral's weight of {a.base} (validation/beyond/sweep_integral.py)")
    out.line()
    out.line(f"Schedule: e_RMS of x_Meas, the mean of {a.seeds} seeds (9100+), / the bound on the controller's method and "
             f"/ the rig loop's. Disturbances: the paired peak excursion / the rig loop's ({a.seeds} seeds, 9700+). "
             f"The tables' targets: schedule ≤ {B.BOUND_RATIO} × the bound and ≤ {B.RIG_RATIO} × the rig loop's; "
             "disturbances ≤ 0.5 × the rig loop's.")
    out.line()
    head = ["q_i"] + [f"{f} e_RMS (/ bound, / rig)" for f in B.SCHEDULE] + [f"{f} / rig" for f in B.DISTURBANCES]
    rows = []
    for c in B.NEW:
        r = [c.split()[1]]
        for f in B.SCHEDULE:
            m = sched[f, c]
            r.append(f"{m['e']:.3f} ({m['e'] / m['bound']:.3f}, {m['e'] / sched[f, 'rig']['e']:.3f})")
        r += [f"{dist[f, c][0] / dist[f, 'rig'][0]:.2f}" for f in B.DISTURBANCES]
        rows.append(r)
    out.table(head, rows)
    os.makedirs(a.out, exist_ok=True)
    with open(os.path.join(a.out, "sweep_integral.md"), "w") as f:
        f.write("\n".join(out.md) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
