# Regression run on the reduced-order plant (plant.model: reduced): the integral loop holds x_Des 13 in through
# the hole (Disturbance I at 2 s), noise on; 4 s in a few milliseconds.
name: regress-reduced-hole
seed: 24
duration_s: 4.0
run_sequence: {tare_s: 0.5, tare_deg: 0}
ramp_program: {type: steps, steps: [[0, 17]]}
x_des: {steps: [[0, 13], [3, 14]]}
controller: {mode: integral, ki_deg_per_in_s: 1.5, start_s: 0.8}
measurement: {method: rise_50}
plant: {model: reduced}
disturbances: {hole: {open_s: 2.0}}
