# Run 4.10 (Table 4.1). Five-level APRBS (App D: c = [1, -1, 1, 2], 0.1 s per level) after the tare; 10 kHz.
# Generated once from the dissertation's tables; edit freely (stc run --schema lists every key).
name: run-4.10
family: "4.10"
description: "APRBS 16-20 deg at 10 kHz, Table 4.1"
seed: 410
duration_s: 12.0
sample_rate_hz: 10000
operating_point: {p0_psia: 24.45, t0_R: 520}
run_sequence: {tare_s: 2.0, tare_deg: 0}
ramp_program:
  type: aprbs
  levels_deg: [16, 17, 18, 19, 20]
  hold_s: 0.1
measurement: {method: rise_50}
