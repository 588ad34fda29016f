#!/usr/bin/env python3
"""Test vectors for controller/design/delay_lqg (tests/controller/design/test_delay_lqg.cpp), built independently
of the C++ with scipy.linalg.solve_discrete_are. Writes tests/vectors/delay_lqg.csv: one row per case with the
LQR gain on [xi; q], and the Kalman filter gain M (n x 2, row-major).

The model (docs/results/beyond-the-rig.md, "What they assume"): xi = [x | servo (2, companion) | d registers | w | w_s]
  x(k+1)  = a x + (1 - a)(b2 s1 + b1 s2 + w + w_s),   s = C_s x_s = b2 s1 + b1 s2
  s1(k+1) = s2,  s2(k+1) = a2 s1 + a1 s2 + r_1,  r_i(k+1) = r_{i+1},  r_d(k+1) = v
  w(k+1) = rho w,  w_s(k+1) = rho_s w_s
    python3 tests/vectors/gen_delay_lqg_vectors.py > tests/vectors/delay_lqg.csv
"""
import numpy as np
from scipy.linalg import solve_discrete_are

A1, A2, B1, B2 = 1.6958, -0.7189, 0.012204, 0.0109


def model(d, tau, tau_w, tau_s, T=1e-3):
    n = 1 + 2 + d + 2
    a, rho, rho_s = np.exp(-T / tau), np.exp(-T / tau_w), np.exp(-T / tau_s)
    A = np.zeros((n, n))
    A[0, 0] = a
    A[0, 1], A[0, 2] = (1 - a) * B2, (1 - a) * B1
    A[0, n - 2] = A[0, n - 1] = 1 - a
    A[1, 2] = 1
    A[2, 1], A[2, 2] = A2, A1
    if d > 0:
        A[2, 3] = 1  # the oldest register drives the servo
        for i in range(d - 1):
            A[3 + i, 4 + i] = 1
    B = np.zeros((n, 1))
    if d > 0:
        B[3 + d - 1, 0] = 1
    else:
        B[2, 0] = 1
    A[n - 2, n - 2], A[n - 1, n - 1] = rho, rho_s
    C = np.zeros((2, n))
    C[0, 0] = 1
    C[1, 1], C[1, 2] = B2, B1
    return A, B, C, rho, rho_s


def lqr(A, B, C, qx, qi, r):
    n = A.shape[0]
    Aq = np.zeros((n + 1, n + 1))
    Aq[:n, :n] = A
    Aq[n, :n] = -C[0]
    Aq[n, n] = 1
    Bq = np.vstack([B, [[0]]])
    Q = np.zeros((n + 1, n + 1))
    Q[0, 0], Q[n, n] = qx, qi
    P = solve_discrete_are(Aq, Bq, Q, np.array([[r]]))
    K = np.linalg.solve(np.array([[r]]) + Bq.T @ P @ Bq, Bq.T @ P @ Aq)
    return K.ravel()


def kalman(A, C, rho, rho_s, meas, phi, dist, slow, servo, le):
    n = A.shape[0]
    W = np.zeros((n, n))
    W[0, 0] = le ** 2
    W[1, 1] = W[2, 2] = servo ** 2
    W[n - 2, n - 2] = dist ** 2 * (1 - rho ** 2)
    W[n - 1, n - 1] = slow ** 2 * (1 - rho_s ** 2)
    V = np.diag([meas ** 2, phi ** 2])
    P = solve_discrete_are(A.T, C.T, W, V)
    return P @ C.T @ np.linalg.inv(C @ P @ C.T + V)


cases = [  # name, d, tau, tau_w, tau_s, qx, qi, r, meas, phi, dist, slow, servo, le
    ("d3", 3, 0.058, 0.01, 1.0, 1.0, 1e-4, 0.03, 0.35, 0.01, 3.3, 1.0, 0.01, 0.005),
    ("d0", 0, 0.040, 0.01, 2.0, 2.0, 1e-3, 0.3, 0.5, 0.02, 1.0, 0.3, 0.02, 0.01),
    ("d18", 18, 0.060, 0.01, 1.0, 1.0, 1e-4, 0.03, 0.35, 0.01, 3.5, 1.0, 0.01, 0.005),
]
print("case,delay,tau_s,tau_w_s,tau_slow_s,q_x,q_i,r,meas,phi,dist,slow,servo,le,k,m")
for c in cases:
    name, d, tau, tw, ts, qx, qi, r, meas, phi, dist, slow, servo, le = c
    A, B, C, rho, rho_s = model(d, tau, tw, ts)
    k = lqr(A, B, C, qx, qi, r)
    m = kalman(A, C, rho, rho_s, meas, phi, dist, slow, servo, le)
    print(",".join([name] + [repr(v) for v in c[1:]] + [" ".join(repr(float(v)) for v in k),
                                                        " ".join(repr(float(v)) for v in m.ravel())]))
