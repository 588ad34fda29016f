# Round trip of `stc calibrate --logs` (validation/calibrate/round_trip_logs.py): a rig's static-map run — the
# tare, then the ramp raised in half degrees over the part of the monotone branch where the LE is in the array
# (18-20.5 deg: 16 -> 5 in on this rig), 2.5 s at each (the static map and its curvature).
name: rt-static
seed: 51
duration_s: 17.0
sample_rate_hz: 1000
operating_point: {p0_psia: 23.6, t0_R: 520}
run_sequence: {tare_s: 2.0, tare_deg: 0}
ramp_program: {type: stairs, start_deg: 18.0, stop_deg: 20.5, step_deg: 0.5, dwell_s: 2.5}
measurement: {method: rise_50}
output: {truth: false}
