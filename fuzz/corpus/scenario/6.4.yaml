# Run 6.4 (Table 6.2). x_Des 3.75 and 6.75 in, measurement vs optical.
# Generated once from the dissertation's tables; edit freely (stc run --schema lists every key).
# P0 from Re: 3.26e-6 psia per 1/ft (Table 5.1's ratio; the tables' Re came from the measured tare).
# controller: the Ch VI stack, variant rig (the integral loop through the inverse static map, the observers
# logged), designed by `stc design` from the plant's own map at Re 4.5e6/ft (controllers/plant_re4.5.yaml; how it
# was made: validation/make_controllers.sh). measurement: x_Meas with closed-loop edge rules (docs/results/control.md).
name: run-6.4
family: "6.4"
description: "x_Des 3.75 and 6.75 in, measurement vs optical"
seed: 604
duration_s: 11.0
operating_point: {p0_psia: 14.93, t0_R: 515}
run_sequence: {tare_s: 2.0, tare_deg: 0}
ramp_program:
  type: steps
  steps: [[0, 17]]
x_des:
  schedule_in: [3.75, 6.75]
  start_s: 3.0
  dwell_s: 4.0
controller: {mode: stack, file: controllers/plant_re4.5.yaml, start_s: 3.0}
measurement: {method: rise_50, no_crossing_in: 19.0, at_first_station_in: 1.5, min_rise_ratio: 1.6}
