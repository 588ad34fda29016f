# Run 4.12 (Table 4.1). Five-level APRBS (App D: c = [1, -1, 1, 2], 0.1 s per level) after the tare; 10 kHz.
# Generated once from the dissertation's tables; edit freely (stc run --schema lists every key).
name: run-4.12
family: "4.12"
description: "APRBS 16-20 deg at 10 kHz, Table 4.1"
seed: 412
duration_s: 12.0
sample_rate_hz: 10000
operating_point: {p0_psia: 23.82, t0_R: 525}
run_sequence: {tare_s: 2.0, tare_deg: 0}
ramp_program:
  type: aprbs
  levels_deg: [16, 17, 18, 19, 20]
  hold_s: 0.1
measurement: {method: rise_50}
