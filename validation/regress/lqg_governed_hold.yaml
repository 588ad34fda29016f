# Regression run: the lqg controller with its constraint layer (docs/results/beyond-the-rig.md, "Keeping the train in
# view"; controller_lqg_governed.yaml, a copy of the library's) on the quasi-1D plant, x_Des 12 -> 2 in, upstream of
# what the layer admits, noise off: the reference stops at the nearest safe point and the steady error is that
# point's distance from x_Des.
name: regress-lqg-governed-hold
seed: 23
duration_s: 3.5
run_sequence: {tare_s: 0.5, tare_deg: 0}
ramp_program: {type: steps, steps: [[0, 17]]}
x_des: {steps: [[0, 12], [1.5, 2]]}
controller: {mode: stack, start_s: 0.8, file: controller_lqg_governed.yaml}
measurement: {method: rise_50, no_crossing_in: 19.0, at_first_station_in: 1.5, min_rise_ratio: 1.6}
noise: {throat_sigma: 0, transducers: false}
