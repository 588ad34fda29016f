# Test run: APRBS at a lower Reynolds number (P0 20 psia), other levels and seed, 10 kHz
name: le-test-low-re
description: "Test run: APRBS at a lower Reynolds number (P0 20 psia), other levels and seed, 10 kHz"
seed: 4011
duration_s: 12.0
sample_rate_hz: 10000
operating_point: {p0_psia: 20.0, t0_R: 520}
run_sequence: {tare_s: 2.0, tare_deg: 0}
ramp_program:
  type: aprbs
  levels_deg: [12.5, 15, 17, 19, 20.5]
  hold_s: 0.1
measurement: {method: rise_50}
