# Regression run: the integral loop on the quasi-1D plant follows x_Des 12 -> 14 in (noise off).
name: regress-integral-step
seed: 21
duration_s: 3.0
run_sequence: {tare_s: 0.5, tare_deg: 0}
ramp_program: {type: steps, steps: [[0, 17]]}
x_des: {steps: [[0, 12], [1.5, 14]]}
controller: {mode: integral, ki_deg_per_in_s: 1.5, start_s: 0.8}
measurement: {method: rise_50}
noise: {throat_sigma: 0, transducers: false}   # noise off: the metrics show the loop's own dynamics
