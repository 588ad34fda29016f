# The template's identification run: APRBS over the whole branch (the LE from ahead of station 1 to beyond station 14), P0 24.45 psia, 10 kHz
name: le-train
description: "The template's identification run: APRBS over the whole branch (the LE from ahead of station 1 to beyond station 14), P0 24.45 psia, 10 kHz"
seed: 4001
duration_s: 12.0
sample_rate_hz: 10000
operating_point: {p0_psia: 24.45, t0_R: 520}
run_sequence: {tare_s: 2.0, tare_deg: 0}
ramp_program:
  type: aprbs
  levels_deg: [13, 15.5, 17.5, 19.5, 21]
  hold_s: 0.1
measurement: {method: rise_50}
