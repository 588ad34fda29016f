# Test run: APRBS at the Ch IV P0 with the widest levels and another seed, 10 kHz
name: le-test-wide
description: "Test run: APRBS at the Ch IV P0 with the widest levels and another seed, 10 kHz"
seed: 4013
duration_s: 12.0
sample_rate_hz: 10000
operating_point: {p0_psia: 24.45, t0_R: 520}
run_sequence: {tare_s: 2.0, tare_deg: 0}
ramp_program:
  type: aprbs
  levels_deg: [12.5, 15, 17.5, 20, 21]
  hold_s: 0.1
measurement: {method: rise_50}
