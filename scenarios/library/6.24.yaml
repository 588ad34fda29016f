# Run 6.24 (Table 6.7). Disturbance I: the 13.258 in hole opened at 6 s, control off, x_Des 12.75 in.
# Generated once from the dissertation's tables; edit freely (stc run --schema lists every key).
# control off: the ramp held open loop at an angle near x_Des (16 deg ~ 15.75 in, 17 deg ~ 12.75 in at high Re).
name: run-6.24
family: "6.24"
description: "hole at 6 s, control off, x_Des 12.75 in"
seed: 624
duration_s: 10.0
operating_point: {p0_psia: 23.18, t0_R: 515}
run_sequence: {tare_s: 2.0, tare_deg: 0}
ramp_program:
  type: steps
  steps: [[0, 17]]
x_des:
  steps: [[0, 12.75]]
measurement: {method: rise_50}
disturbances:
  hole: {open_s: 6.0, diameter_in: 0.2}
