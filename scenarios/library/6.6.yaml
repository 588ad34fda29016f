# Run 6.6 (Table 6.2). x_Des 12.75 and 15.75 in, measurement vs optical.
# Generated once from the dissertation's tables; edit freely (stc run --schema lists every key).
# controller: the integral stand-in until the control stack (issue 8). The dissertation's K_I acts on the inverse-map
# input; here ki is in deg/(in s), scaled 1.0 / 1.5 / 2.0 for K_I 0.005 / 0.0075 / 0.01 (runs 6.1-6.3).
# P0 from Re: 3.26e-6 psia per 1/ft (Table 5.1's ratio; the tables' Re came from the measured tare).
name: run-6.6
family: "6.6"
description: "x_Des 12.75 and 15.75 in, measurement vs optical"
seed: 606
duration_s: 11.0
operating_point: {p0_psia: 14.77, t0_R: 515}
run_sequence: {tare_s: 2.0, tare_deg: 0}
ramp_program:
  type: steps
  steps: [[0, 17]]
x_des:
  schedule_in: [12.75, 15.75]
  start_s: 3.0
  dwell_s: 4.0
controller: {mode: integral, ki_deg_per_in_s: 1.5, phi_min_deg: 9, phi_max_deg: 21, start_s: 3.0}
measurement: {method: rise_50}
