# Run 6.15 (Table 6.6). 40 samples per set at 1 kHz (residual spike at 25 Hz).
# Generated once from the dissertation's tables; edit freely (stc run --schema lists every key).
# P0 from Re: 3.26e-6 psia per 1/ft (Table 5.1's ratio; the tables' Re came from the measured tare).
# controller: the Ch VI stack, variant rig (the integral loop through the inverse static map, the observers
# logged), designed by `stc design` from the plant's own map at Re 7.0e6/ft (controllers/plant_re7.0.yaml; how it
# was made: validation/make_controllers.sh). measurement: x_Meas with closed-loop edge rules (docs/results/control.md).
name: run-6.15
family: "6.15"
description: "40 samples per set at 1 kHz (residual spike at 25 Hz)"
seed: 615
duration_s: 16.0
samples_per_set: 40
set_boundary_glitch: true
operating_point: {p0_psia: 22.85, t0_R: 515}
run_sequence: {tare_s: 2.0, tare_deg: 0}
ramp_program:
  type: steps
  steps: [[0, 17]]
x_des:
  steps: [[0, 12]]
controller: {mode: stack, file: controllers/plant_re7.0.yaml, start_s: 3.0}
measurement: {method: rise_50, no_crossing_in: 19.0, at_first_station_in: 1.5, min_rise_ratio: 1.6}
