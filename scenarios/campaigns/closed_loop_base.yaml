# The base scenario of the campaigns in this folder: a short closed-loop run on the quasi-1D plant. One second of
# tare, the ramp at 17 deg, the integral loop closes at 1.5 s and follows x_Des 12 -> 14 in; the hole
# (Disturbance I) opens at 3 s. Noise on. About 0.2 s of wall time.
name: campaign-base
description: "closed loop, x_Des 12 -> 14 in, hole at 3 s"
seed: 1
duration_s: 4.0
operating_point: {p0_psia: 23.64, t0_R: 520}
run_sequence: {tare_s: 1.0, tare_deg: 0}
ramp_program:
  type: steps
  steps: [[0, 17]]
x_des:
  steps: [[0, 12], [2, 14]]
controller: {mode: integral, ki_deg_per_in_s: 1.5, phi_min_deg: 9, phi_max_deg: 21, start_s: 1.5}
measurement: {method: rise_50}
disturbances: {hole: {open_s: 3.0}}
