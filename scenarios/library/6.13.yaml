# Run 6.13 (Table 6.6). 20 samples per set at 1 kHz (residual spike at 50 Hz).
# Generated once from the dissertation's tables; edit freely (stc run --schema lists every key).
# controller: the integral stand-in until the control stack (issue 8). The dissertation's K_I acts on the inverse-map
# input; here ki is in deg/(in s), scaled 1.0 / 1.5 / 2.0 for K_I 0.005 / 0.0075 / 0.01 (runs 6.1-6.3).
# P0 from Re: 3.26e-6 psia per 1/ft (Table 5.1's ratio; the tables' Re came from the measured tare).
name: run-6.13
family: "6.13"
description: "20 samples per set at 1 kHz (residual spike at 50 Hz)"
seed: 613
duration_s: 8.0
samples_per_set: 20
set_boundary_glitch: true
operating_point: {p0_psia: 22.85, t0_R: 515}
run_sequence: {tare_s: 2.0, tare_deg: 0}
ramp_program:
  type: steps
  steps: [[0, 17]]
x_des:
  steps: [[0, 12]]
controller: {mode: integral, ki_deg_per_in_s: 1.5, phi_min_deg: 9, phi_max_deg: 21, start_s: 3.0}
measurement: {method: rise_50}
