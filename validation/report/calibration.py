#!/usr/bin/python3
"""Plant calibration residuals: `stc plant static-map` (steady state per angle) at the operating points of
Eq 5.16–5.18 against the dissertation's cubic maps (validation/dissertation_maps.hpp), plus the §5.5 spot checks
and the calibration file's own raised-ramp residual summary.
    validation/report/calibration.py [--stc build/default/app/stc] [--out DIR]   → DIR/calibration.md, PNG"""
import os
import re
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import common as C  # noqa: E402


def maps():
    """(equation, Re, p0, t0, c3, c2, c1, c0) parsed from validation/dissertation_maps.hpp."""
    txt = open(os.path.join(C.ROOT, "validation", "dissertation_maps.hpp")).read()
    out = []
    for m in re.finditer(r'RampMap kEq\w+\{"([\d.]+)",\s*([^}]*)\}', txt):
        out.append((m.group(1),) + tuple(float(v) for v in m.group(2).split(",")))
    return out


def static_map(ctx, eq):
    """`stc plant static-map` at Eq EQ's operating point against the equation: dict of phi, x (plant, NaN where
    unstarted/not formed), x_eq, the rms/max Δx on the monotone branch 12–20° and over 9–20°."""
    def compute():
        _, re_, p0, t0, c3, c2, c1, c0 = next(m for m in maps() if m[0] == eq)
        j = ctx.js(["plant", "static-map", "--ramp-deg", "9:20:0.5", "--p0-psia", p0, "--t0-R", t0])
        phi = np.array([r["ramp_deg"] for r in j["map"]])
        x = np.array([r["x_le_in"] if r["formed"] and not r["unstarted"] else np.nan for r in j["map"]])
        xe = ((c3 * phi + c2) * phi + c1) * phi + c0
        dx = x - xe
        br = (phi >= 12) & np.isfinite(dx)
        al = np.isfinite(dx)
        return {"re": re_, "p0": p0, "t0": t0, "phi": phi, "x": x, "x_eq": xe,
                "rms_branch": float(np.sqrt(np.mean(dx[br] ** 2))), "max_branch": float(np.max(np.abs(dx[br]))),
                "rms_all": float(np.sqrt(np.mean(dx[al] ** 2))), "max_all": float(np.max(np.abs(dx[al]))),
                "missing": int((~al).sum())}
    return ctx.memoized(("static_map", eq), compute)


def build(ctx):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    md = ["## Plant calibration residuals (static maps φ → x_LE)\n",
          "`stc plant static-map --ramp-deg 9:20:0.5 --p0-psia P0 --t0-R T0 --json` (steady state at each angle, "
          "fitted solver) against Eq 5.16–5.18 at each map's operating point (Table 5.1, mean of its two runs). "
          "The residual rows also restrict to the monotone branch, 12–20°. Below about 11.5°, the plant's LE "
          "moves upstream again, and the rig's data there came from a raised ramp.\n"]
    rows = []
    fig, ax = plt.subplots(1, 1, figsize=(7, 4.5))
    for eq, *_ in maps():
        sm = static_map(ctx, eq)
        phi, x, xe = sm["phi"], sm["x"], sm["x_eq"]
        rows.append((f"Eq {eq} (Re {sm['re']:.2e}): rms Δx 12–20°, in", 0.0, sm["rms_branch"],
                     f"max {sm['max_branch']:.2f} in"))
        rows.append((f"Eq {eq}: rms Δx 9–20°, in", 0.0, sm["rms_all"],
                     f"max {sm['max_all']:.2f} in, {sm['missing']} angles unstarted/not formed"))
        l, = ax.plot(phi, xe, "--", lw=1, label=f"Eq {eq}")
        ax.plot(phi, x, "o-", ms=3, color=l.get_color(), label=f"plant, P0 {sm['p0']:g}")
        if eq == "5.18":
            spot = {12: 19.3, 16: 15.3, 18: 10.6, 20: 4.0}
            srows = [(f"φ = {a}°: x_LE, in", v, float(x[np.argmin(np.abs(phi - a))])) for a, v in spot.items()]
    md.append(C.table(rows))
    md.append("\n### §5.5 spot check of Eq 5.18 (Re 7.24e6)\n")
    md.append(C.table(srows))
    ax.set_xlabel("ramp φ, deg")
    ax.set_ylabel("x_LE, in")
    ax.legend(fontsize=7)
    ax.set_title("static maps: plant (steady) vs Eq 5.16–5.18")
    fig.tight_layout()
    fig.savefig(os.path.join(ctx.out, "calibration_maps.png"), dpi=110)
    plt.close(fig)
    md.append("\n![static maps](calibration_maps.png)\n")
    cal = open(C.calibration_path()).read()
    summ = cal[cal.find("summary:"):]
    summ = re.sub(r"\n[a-z_]+:[\s\S]*", "", summ, count=1).strip()  # up to the next top-level section
    md.append(f"\nThe calibration file's own residual summary (`{os.path.relpath(C.calibration_path(), C.ROOT)}`, raised-ramp maps, "
              "its grid, x against Eq 5.16–5.18 and P_BP/P0 against Eq 5.15):\n\n```\n" + summ + "\n```\n")
    md.append("\nThe solver cross-check (fitted vs captured, ≤ 0.2 in on the static maps) is in "
              "[`validation/solver_comparison.md`](../solver_comparison.md).\n")
    return "\n".join(md)


if __name__ == "__main__":
    C.standalone(__doc__, build, "calibration.md")
