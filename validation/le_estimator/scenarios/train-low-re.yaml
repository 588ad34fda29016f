# The template's identification run at a lower Reynolds number (P0 20 psia): its second profile
name: le-train-low-re
description: "Template identification at P0 20 psia"
seed: 4003
duration_s: 12.0
sample_rate_hz: 10000
operating_point: {p0_psia: 20.0, t0_R: 520}
run_sequence: {tare_s: 2.0, tare_deg: 0}
ramp_program:
  type: aprbs
  levels_deg: [13, 15.5, 17.5, 19.5, 21]
  hold_s: 0.1
measurement: {method: rise_50}
