# The base scenario of the robustness campaigns (docs/results/beyond-the-rig.md): x_Des 12 -> 8 -> 15 -> 10 in and the
# hole (Disturbance I, 0.1 in) opened at 10 s; the control stack engages at 3 s. The campaigns
# (campaign_{rig,lqr,lqg}.yaml) set the controller file and disperse the Reynolds number, the controller's model
# errors and the noise seed. The set points stay inside every Re's reachable branch (x_LE 2.5 to 17.3 in at Re 4.5)
# and 5.4 in or more from station 1: at Table 6.1's 5 in the plant's LE noise (0.8-1 in rms in closed loop) reaches
# station 1 within a few seconds under any of the loops, and the truth's unstart flag would count the noise.
name: beyond-campaign-base
description: "x_Des 12 -> 8 -> 15 -> 10 in, hole at 10 s, stack engaged at 3 s"
seed: 1
duration_s: 12.0
operating_point: {re_per_ft: 7.0e6, t0_R: 515}
run_sequence: {tare_s: 2.0, tare_deg: 0}
ramp_program: {type: steps, steps: [[0, 17]]}
x_des:
  steps: [[0, 12], [3, 8], [6, 15], [9, 10]]
controller: {mode: stack, file: ../../scenarios/library/controllers/plant_re7.0.yaml, start_s: 3.0}
measurement: {method: rise_50, no_crossing_in: 19.0, at_first_station_in: 1.5, min_rise_ratio: 1.6}
disturbances:
  hole: {open_s: 10.0, diameter_in: 0.1}
