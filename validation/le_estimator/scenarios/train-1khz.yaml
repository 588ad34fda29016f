# The same identification run at the control loop's 1 kHz (the filter is tuned at the rate it runs)
name: le-train-1khz
description: "The same identification run at the control loop's 1 kHz (the filter is tuned at the rate it runs)"
seed: 4002
duration_s: 12.0
sample_rate_hz: 1000
operating_point: {p0_psia: 24.45, t0_R: 520}
run_sequence: {tare_s: 2.0, tare_deg: 0}
ramp_program:
  type: aprbs
  levels_deg: [13, 15.5, 17.5, 19.5, 21]
  hold_s: 0.1
measurement: {method: rise_50}
