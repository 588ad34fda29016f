# Run 6.23 (Table 6.7). Disturbance I: the 13.258 in hole opened at 6 s, control on, x_Des 12.75 in.
# Generated once from the dissertation's tables; edit freely (stc run --schema lists every key).
# controller: the integral stand-in until the control stack (issue 8). The dissertation's K_I acts on the inverse-map
# input; here ki is in deg/(in s), scaled 1.0 / 1.5 / 2.0 for K_I 0.005 / 0.0075 / 0.01 (runs 6.1-6.3).
# P0 from Re: 3.26e-6 psia per 1/ft (Table 5.1's ratio; the tables' Re came from the measured tare).
name: run-6.23
family: "6.23"
description: "Disturbance I: the 13.258 in hole opened at 6 s, control on, x_Des 12.75 in"
seed: 623
duration_s: 10.0
operating_point: {p0_psia: 23.02, t0_R: 515}
run_sequence: {tare_s: 2.0, tare_deg: 0}
ramp_program:
  type: steps
  steps: [[0, 17]]
x_des:
  steps: [[0, 12.75]]
controller: {mode: integral, ki_deg_per_in_s: 1.5, phi_min_deg: 9, phi_max_deg: 21, start_s: 3.0}
measurement: {method: rise_50}
disturbances:
  hole: {open_s: 6.0, diameter_in: 0.2}
