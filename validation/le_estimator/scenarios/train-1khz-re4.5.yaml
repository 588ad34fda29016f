# The 1 kHz identification run at P0 15.0 psia (the Ch VI runs' Reynolds numbers reach down to P0 14.8)
name: le-train-1khz-re4.5
description: "Template identification at 1 kHz, P0 15.0 psia"
seed: 4005
duration_s: 12.0
sample_rate_hz: 1000
operating_point: {p0_psia: 15.0, t0_R: 520}
run_sequence: {tare_s: 2.0, tare_deg: 0}
ramp_program:
  type: aprbs
  levels_deg: [11, 13, 15, 17, 18.5]
  hold_s: 0.1
measurement: {method: rise_50}
