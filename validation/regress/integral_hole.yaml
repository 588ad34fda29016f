# Regression run: Disturbance I (the hole opens at 1.5 s) rejected by the integral loop at x_Des 13 in.
name: regress-integral-hole
seed: 23
duration_s: 3.0
run_sequence: {tare_s: 0.5, tare_deg: 0}
ramp_program: {type: steps, steps: [[0, 16]]}
x_des: {steps: [[0, 13]]}
controller: {mode: integral, ki_deg_per_in_s: 1.5, start_s: 0.8}
measurement: {method: rise_50}
disturbances: {hole: {open_s: 1.5}}
