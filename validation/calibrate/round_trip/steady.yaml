# Round trip of `stc calibrate --logs`: a rig's steady run at another P0 — the tare, then 19 deg held 20 s (the LE
# mid-array).
name: rt-steady
seed: 53
duration_s: 22.0
sample_rate_hz: 1000
operating_point: {p0_psia: 21.5, t0_R: 515}
run_sequence: {tare_s: 2.0, tare_deg: 0}
ramp_program: {type: steps, steps: [[0, 19]]}
measurement: {method: rise_50}
output: {truth: false}
