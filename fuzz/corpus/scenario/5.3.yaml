# Run 5.3 (Table 5.1). Static map: the ramp raised 9 -> 20 deg in 0.5 deg steps (dwell not given: 0.5 s).
# Generated once from the dissertation's tables; edit freely (stc run --schema lists every key).
name: run-5.3
family: "5.3"
description: "static-map stairs 9-20 deg, Table 5.1"
seed: 503
duration_s: 13.5
operating_point: {p0_psia: 14.85, t0_R: 512}
run_sequence: {tare_s: 2.0, tare_deg: 0}
ramp_program: {type: stairs, start_deg: 9, stop_deg: 20, step_deg: 0.5, dwell_s: 0.5}
measurement: {method: rise_50}
