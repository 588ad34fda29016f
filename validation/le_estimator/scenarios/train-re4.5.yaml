# The 10 kHz identification run at P0 15 psia (the Ch IV runs reach down to P0 15.84)
name: le-train-re4.5
description: "Template identification at 10 kHz, P0 15 psia"
seed: 4007
duration_s: 12.0
sample_rate_hz: 10000
operating_point: {p0_psia: 15.0, t0_R: 520}
run_sequence: {tare_s: 2.0, tare_deg: 0}
ramp_program:
  type: aprbs
  levels_deg: [11, 13, 15, 17, 18.5]
  hold_s: 0.1
measurement: {method: rise_50}
