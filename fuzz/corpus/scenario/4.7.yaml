# Run 4.7 (Table 4.1). Ramp raised quickly (~20 ms) to 19.25 deg after the tare; sampled at 10 kHz (Ch IV).
# Generated once from the dissertation's tables; edit freely (stc run --schema lists every key).
name: run-4.7
family: "4.7"
description: "step to 19.25 deg at 10 kHz, Table 4.1"
seed: 407
duration_s: 5.0
sample_rate_hz: 10000
operating_point: {p0_psia: 24.44, t0_R: 520}
run_sequence: {tare_s: 2.0, tare_deg: 0}
ramp_program:
  type: steps
  steps: [[0, 19.25]]
measurement: {method: rise_50}
