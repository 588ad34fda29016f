# The template's identification run at a higher Reynolds number (P0 27 psia): its third profile
name: le-train-high-re
description: "Template identification at P0 27 psia"
seed: 4004
duration_s: 12.0
sample_rate_hz: 10000
operating_point: {p0_psia: 27.0, t0_R: 520}
run_sequence: {tare_s: 2.0, tare_deg: 0}
ramp_program:
  type: aprbs
  levels_deg: [13, 15.5, 17.5, 19.5, 20.8]
  hold_s: 0.1
measurement: {method: rise_50}
