#!/usr/bin/python3
"""Independent cross-check vectors for sim/gas: every relation evaluated with numpy from the textbook
formulas (NACA 1135 forms), and the Mach numbers of the two-branch inverses found with scipy.optimize.brentq
in a form different from the C++ (plain A/A*, not its logarithm). Committed output: gas_vectors.csv.
Regenerate: /usr/bin/python3 tests/vectors/gen_gas_vectors.py > tests/vectors/gas_vectors.csv"""
import numpy as np
from scipy.optimize import brentq


def isen(M, g):
    T = 1 + 0.5 * (g - 1) * M**2
    return dict(p_p0=T ** (-g / (g - 1)), t_t0=1 / T, rho_rho0=T ** (-1 / (g - 1)),
                a_astar=(1 / M) * ((2 / (g + 1)) * T) ** ((g + 1) / (2 * (g - 1))))


def shock(M, g):
    M2 = np.sqrt(((g - 1) * M**2 + 2) / (2 * g * M**2 - (g - 1)))
    p = (2 * g * M**2 - (g - 1)) / (g + 1)
    r = (g + 1) * M**2 / ((g - 1) * M**2 + 2)
    # p02/p01 via the total pressures of both sides: p0 = p (1 + (g-1)/2 M^2)^(g/(g-1))
    p02 = p * (1 + 0.5 * (g - 1) * M2**2) ** (g / (g - 1)) / (1 + 0.5 * (g - 1) * M**2) ** (g / (g - 1))
    return dict(m2=M2, p2_p1=p, t2_t1=p / r, rho2_rho1=r, p02_p01=p02)


def fanno(M, g):
    f = (1 - M**2) / (g * M**2) + (g + 1) / (2 * g) * np.log((g + 1) * M**2 / (2 + (g - 1) * M**2))
    t = (g + 1) / (2 + (g - 1) * M**2)
    return dict(fanno_4fl_d=f, p_pstar=np.sqrt(t) / M, t_tstar=t, rho_rhostar=np.sqrt(1 / t) / M,
                p0_p0star=(1 / M) * ((2 + (g - 1) * M**2) / (g + 1)) ** ((g + 1) / (2 * (g - 1))))


print("gamma,mach,quantity,value")
for g in (1.3, 1.4, 5.0 / 3.0):
    for M in (0.05, 0.3, 0.7, 0.95, 1.2, 1.8, 2.5, 4.0, 8.0):
        rows = {**isen(M, g), **{k: v for k, v in fanno(M, g).items()}}
        if M > 1:
            rows.update(shock(M, g))
        for k, v in rows.items():
            print(f"{g!r},{M!r},{k},{v!r}")
    # Inverses by brentq on the plain functions: Mach numbers for given A/A* and 4fL*/D on both branches.
    for a in (1.05, 1.43898, 3.0):
        msub = brentq(lambda m: isen(m, g)["a_astar"] - a, 1e-6, 1.0, xtol=1e-15, rtol=1e-15)
        msup = brentq(lambda m: isen(m, g)["a_astar"] - a, 1.0, 50.0, xtol=1e-15, rtol=1e-15)
        print(f"{g!r},{msub!r},inv_a_astar_subsonic,{a!r}")
        print(f"{g!r},{msup!r},inv_a_astar_supersonic,{a!r}")
    for f4 in (0.05, 0.24, 0.45):
        msub = brentq(lambda m: fanno(m, g)["fanno_4fl_d"] - f4, 1e-3, 1.0, xtol=1e-15, rtol=1e-15)
        msup = brentq(lambda m: fanno(m, g)["fanno_4fl_d"] - f4, 1.0, 1e3, xtol=1e-15, rtol=1e-15)
        print(f"{g!r},{msub!r},inv_fanno_subsonic,{f4!r}")
        print(f"{g!r},{msup!r},inv_fanno_supersonic,{f4!r}")
