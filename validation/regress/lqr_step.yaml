# Regression run: the scheduled lqr controller (docs/results/beyond-the-rig.md; controller_lqr.yaml, a copy of the
# library's) on the quasi-1D plant, x_Des 12 -> 14 in, noise off: the metrics show the loop's own dynamics.
name: regress-lqr-step
seed: 22
duration_s: 3.0
run_sequence: {tare_s: 0.5, tare_deg: 0}
ramp_program: {type: steps, steps: [[0, 17]]}
x_des: {steps: [[0, 12], [1.5, 14]]}
controller: {mode: stack, start_s: 0.8, file: controller_lqr.yaml}
measurement: {method: rise_50, no_crossing_in: 19.0, at_first_station_in: 1.5, min_rise_ratio: 1.6}
noise: {throat_sigma: 0, transducers: false}
