# Run 4.4 (Table 4.1). Ramp raised quickly (~20 ms) to 17.5 deg after the tare; sampled at 10 kHz (Ch IV).
# Generated once from the dissertation's tables; edit freely (stc run --schema lists every key).
name: run-4.4
family: "4.4"
description: "step to 17.5 deg at 10 kHz, Table 4.1"
seed: 404
duration_s: 5.0
sample_rate_hz: 10000
operating_point: {p0_psia: 24.41, t0_R: 519}
run_sequence: {tare_s: 2.0, tare_deg: 0}
ramp_program:
  type: steps
  steps: [[0, 17.5]]
measurement: {method: rise_50}
