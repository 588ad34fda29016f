# Run 6.17 (Table 6.7). Disturbance I: the 13.258 in hole opened at 6 s, control on, x_Des 15.75 in.
# Generated once from the dissertation's tables; edit freely (stc run --schema lists every key).
# P0 from Re: 3.26e-6 psia per 1/ft (Table 5.1's ratio; the tables' Re came from the measured tare).
# controller: the Ch VI stack, variant rig (the integral loop through the inverse static map, the observers
# logged), designed by `stc design` from the plant's own map at Re 4.5e6/ft (controllers/plant_re4.5.yaml; how it
# was made: validation/make_controllers.sh). measurement: x_Meas with closed-loop edge rules (docs/results/control.md).
name: run-6.17
family: "6.17"
description: "Disturbance I: the 13.258 in hole opened at 6 s, control on, x_Des 15.75 in"
seed: 617
duration_s: 10.0
operating_point: {p0_psia: 14.8, t0_R: 515}
run_sequence: {tare_s: 2.0, tare_deg: 0}
ramp_program:
  type: steps
  steps: [[0, 17]]
x_des:
  steps: [[0, 15.75]]
controller: {mode: stack, file: controllers/plant_re4.5.yaml, start_s: 3.0}
measurement: {method: rise_50, no_crossing_in: 19.0, at_first_station_in: 1.5, min_rise_ratio: 1.6}
disturbances:
  hole: {open_s: 6.0, diameter_in: 0.1}
