# Run 4.3 (Table 4.1). Ramp raised quickly (~20 ms) to 17 deg after the tare; sampled at 10 kHz (Ch IV).
# Generated once from the dissertation's tables; edit freely (stc run --schema lists every key).
name: run-4.3
family: "4.3"
description: "step to 17 deg at 10 kHz, Table 4.1"
seed: 403
duration_s: 5.0
sample_rate_hz: 10000
operating_point: {p0_psia: 24.42, t0_R: 520}
run_sequence: {tare_s: 2.0, tare_deg: 0}
ramp_program:
  type: steps
  steps: [[0, 17]]
measurement: {method: rise_50}
