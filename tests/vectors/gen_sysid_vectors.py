#!/usr/bin/python3
"""Reference discretisations for tests/controller/sysid (scipy.signal.cont2discrete, independent of stc).

Writes sysid_c2d.csv: one row per (case, method) with the continuous num/den (descending powers of s), the
sample time, the dead time and scipy's discrete num/den (descending powers of z, den monic, num padded to the
den's length). Rerun: /usr/bin/python3 tests/vectors/gen_sysid_vectors.py (numpy + scipy, Debian python3-scipy).
"""
import os
import numpy as np
from scipy.signal import cont2discrete

CASES = [
    # Eq 5.11: 54.79 (s + 1.31e-3) / (s (s + 61.15)) at 1 kHz -> Eq 5.12
    ("eq5_11", [54.79, 54.79 * 1.31e-3], [1.0, 61.15, 0.0], 1e-3, 0.0),
    # Eq 3.1: 27225 / (s + 164.9)^2 e^{-0.018 s} at 1 kHz -> Eq 3.2 (z^-18)
    ("eq3_1", [27225.0], [1.0, 2 * 164.9, 164.9 ** 2], 1e-3, 0.018),
    # Table 5.2 models 1 and 2 (a biproper lead-lag)
    ("table5_2_lag", [56.1], [1.0, 55.89], 1e-3, 0.0),
    ("table5_2_leadlag", [0.067, 0.067 * 774.0], [1.0, 51.67], 1e-3, 0.0),
    # a third-order case with complex poles and a 0.1 s sample time
    ("third_order", [2.0, 3.0, 5.0], [1.0, 2.0, 9.0, 4.0], 0.1, 0.2),
]


def fmt(v):
    return " ".join(repr(float(x)) for x in v)


def cli_files(here):
    """Small CSV files for the `stc identify` command-line tests (tests/app/CMakeLists.txt)."""
    n = 600
    t = np.arange(n) * 1e-3
    # A 5-level input held 50 samples, through y(k) = 1.5 y(k-1) - 0.56 y(k-2) + 0.05 u(k-1) - 0.01 u(k-2)
    # (poles 0.8, 0.7; DC gain 2/3) after the identity static map: exact ARX(2,2,1) data.
    levels = [16, 17, 18, 19, 20]
    seq = [1, 0, 0, 3, 0, 2, 0, 4, 1, 1, 4, 2]
    u = np.array([levels[seq[(k // 50) % len(seq)]] for k in range(n)], dtype=float)
    y = np.zeros(n)
    y[0] = y[1] = 10.0
    for k in range(2, n):
        y[k] = 1.5 * y[k - 1] - 0.56 * y[k - 2] + 0.05 * u[k - 1] - 0.01 * u[k - 2]
    def write(name, cols, rows):
        with open(os.path.join(here, name), "w") as f:
            f.write(",".join(cols) + "\n")
            for r in rows:
                f.write(",".join(r) + "\n")
    write("sysid_arx.csv", ["t_s", "phi_meas", "x_meas"], [[repr(a), repr(b), repr(c)] for a, b, c in zip(t, u, y)])
    bad = [[repr(a), repr(b), repr(c)] for a, b, c in zip(t, u, y)]
    bad[300][2] = "nan"
    write("sysid_nan.csv", ["t_s", "phi_meas", "x_meas"], bad)
    write("sysid_constant.csv", ["t_s", "phi_meas", "x_meas"], [[repr(a), "17.0", "10.0"] for a in t])
    write("sysid_short.csv", ["t_s", "phi_meas", "x_meas"], [[repr(a), repr(b), repr(c)] for a, b, c in zip(t[:20], u[:20], y[:20])])


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    rows = ["case,method,t_s,delay_s,num_s,den_s,num_z,den_z"]
    for name, num, den, t, delay in CASES:
        for method in ("zoh", "bilinear"):
            nz, dz, _ = cont2discrete((num, den), t, method=method)
            nz = np.atleast_2d(nz)[0]
            nz = np.concatenate([np.zeros(len(dz) - len(nz)), nz]) if len(nz) < len(dz) else nz
            rows.append(",".join([name, "zoh" if method == "zoh" else "tustin", repr(t), repr(delay),
                                  fmt(num), fmt(den), fmt(nz), fmt(dz)]))
    with open(os.path.join(here, "sysid_c2d.csv"), "w") as f:
        f.write("\n".join(rows) + "\n")
    cli_files(here)


if __name__ == "__main__":
    main()
