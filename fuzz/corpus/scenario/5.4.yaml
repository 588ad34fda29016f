# Run 5.4 (Table 5.1). Static map: the ramp raised 9 -> 20 deg in 0.5 deg steps (dwell not given: 0.5 s).
# Generated once from the dissertation's tables; edit freely (stc run --schema lists every key).
name: run-5.4
family: "5.4"
description: "static-map stairs 9-20 deg, Table 5.1"
seed: 504
duration_s: 13.5
operating_point: {p0_psia: 14.86, t0_R: 513}
run_sequence: {tare_s: 2.0, tare_deg: 0}
ramp_program: {type: stairs, start_deg: 9, stop_deg: 20, step_deg: 0.5, dwell_s: 0.5}
measurement: {method: rise_50}
