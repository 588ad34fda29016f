# Test run: APRBS at a higher Reynolds number (P0 27 psia), other levels and seed, 10 kHz
name: le-test-high-re
description: "Test run: APRBS at a higher Reynolds number (P0 27 psia), other levels and seed, 10 kHz"
seed: 4012
duration_s: 12.0
sample_rate_hz: 10000
operating_point: {p0_psia: 27.0, t0_R: 520}
run_sequence: {tare_s: 2.0, tare_deg: 0}
ramp_program:
  type: aprbs
  levels_deg: [13.5, 16, 18, 20, 20.8]
  hold_s: 0.1
measurement: {method: rise_50}
