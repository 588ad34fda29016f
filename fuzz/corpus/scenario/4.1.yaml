# Run 4.1 (Table 4.1). Ramp raised quickly (~20 ms) to 15 deg after the tare; sampled at 10 kHz (Ch IV).
# Generated once from the dissertation's tables; edit freely (stc run --schema lists every key).
name: run-4.1
family: "4.1"
description: "step to 15 deg at 10 kHz, Table 4.1"
seed: 401
duration_s: 5.0
sample_rate_hz: 10000
operating_point: {p0_psia: 24.46, t0_R: 521}
run_sequence: {tare_s: 2.0, tare_deg: 0}
ramp_program:
  type: steps
  steps: [[0, 15]]
measurement: {method: rise_50}
