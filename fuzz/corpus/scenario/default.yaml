# The default scenario (`make run`): a tare, the ramp raised to 17 deg, then steps to 19 and back to 17.5 deg;
# the pressure-rise estimate (x_Meas) runs beside the truth. About half a second of wall time.
name: default
description: "tare 1 s, ramp 17 deg, steps 19 and 17.5 deg, open loop, x_Meas logged"
seed: 1
duration_s: 4.0
sample_rate_hz: 1000
operating_point: {p0_psia: 23.64, t0_R: 520}
run_sequence: {tare_s: 1.0, tare_deg: 0}
ramp_program:
  type: steps
  steps: [[0, 17], [1, 19], [2, 17.5]]
measurement: {method: rise_50}
output: {log: runs/default.h5}
