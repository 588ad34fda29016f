# Run 4.9 (Table 4.1). Four ramp angles [17.5, 19, 17.5, 19] deg with long steady periods (the algorithm-development run); 10 kHz.
# Generated once from the dissertation's tables; edit freely (stc run --schema lists every key).
name: run-4.9
family: "4.9"
description: "steps 17.5, 19, 17.5, 19 deg at 10 kHz, Table 4.1"
seed: 409
duration_s: 14.0
sample_rate_hz: 10000
operating_point: {p0_psia: 24.45, t0_R: 520}
run_sequence: {tare_s: 2.0, tare_deg: 0}
ramp_program:
  type: steps
  steps: [[0, 17.5], [3, 19], [6, 17.5], [9, 19]]
measurement: {method: rise_50}
