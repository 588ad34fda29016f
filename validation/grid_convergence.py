#!/usr/bin/python3
"""Grid convergence of the quantities the controller sees: steady x_LE and P_BP at N, 2N
and 4N cells, the ramp raised from the tare through the given angles at the calibration's operating point.
    validation/grid_convergence.py [--stc build/default/app/stc] [--cells 200] [--angles 14,17,19]
Runs the three grids in parallel (`stc plant static-map --json`) and prints a Markdown table."""
import argparse
import json
import subprocess
from concurrent.futures import ThreadPoolExecutor

ap = argparse.ArgumentParser()
ap.add_argument("--stc", default="build/default/app/stc")
ap.add_argument("--cells", type=int, default=200)
ap.add_argument("--angles", default="14,17,19")
ap.add_argument("--p0-psia", default="23.64")
ap.add_argument("--t0-R", default="511.5")
a = ap.parse_args()
angles = [float(x) for x in a.angles.split(",")]
grids = [a.cells, 2 * a.cells, 4 * a.cells]


def run(n):
    res = []
    for phi in angles:  # each angle from the tare, so every grid follows the same path
        out = subprocess.run([a.stc, "plant", "steady", "--ramp-deg", str(phi), "--cells", str(n), "--p0-psia",
                              a.p0_psia, "--t0-R", a.t0_R, "--json"], capture_output=True, text=True, check=True)
        res.append(json.loads(out.stdout))
    return res


with ThreadPoolExecutor(max_workers=2) as ex:
    results = dict(zip(grids, ex.map(run, grids)))

print(f"P0 {a.p0_psia} psia, T0 {a.t0_R} R\n")
print("| phi (deg) | " + " | ".join(f"x_LE N={n} (in)" for n in grids) + " | " +
      " | ".join(f"P_BP/P0 N={n}" for n in grids) + " | dx N-2N (in) | dP N-2N (%) | dx 2N-4N (in) | dP 2N-4N (%) |")
print("|" + "---|" * (2 * len(grids) + 5))
for k, phi in enumerate(angles):
    x = [results[n][k]["x_le_in"] for n in grids]
    p = [results[n][k]["p_bp_over_p0"] for n in grids]
    print(f"| {phi:g} | " + " | ".join(f"{v:.3f}" for v in x) + " | " + " | ".join(f"{v:.4f}" for v in p) +
          f" | {x[0] - x[1]:+.3f} | {100 * (p[0] - p[1]) / p[1]:+.3f} | {x[1] - x[2]:+.3f} | {100 * (p[1] - p[2]) / p[2]:+.3f} |")
print("\nwall: " + ", ".join(f"N={n}: rtf " + "/".join(f"{r['rtf']:.2f}" for r in results[n]) for n in grids))
