# The 1 kHz identification run at P0 19.0 psia (the Ch VI runs' Reynolds numbers reach down to P0 14.8)
name: le-train-1khz-re5.8
description: "Template identification at 1 kHz, P0 19.0 psia"
seed: 4006
duration_s: 12.0
sample_rate_hz: 1000
operating_point: {p0_psia: 19.0, t0_R: 520}
run_sequence: {tare_s: 2.0, tare_deg: 0}
ramp_program:
  type: aprbs
  levels_deg: [12, 14, 16, 18, 19.5]
  hold_s: 0.1
measurement: {method: rise_50}
