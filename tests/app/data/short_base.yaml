# A short closed-loop scenario for the campaign tests: 1.2 s (0.4 s tare, the loop closes at 0.6 s).
name: short-base
seed: 3
duration_s: 1.2
operating_point: {p0_psia: 23.64, t0_R: 520}
run_sequence: {tare_s: 0.4, tare_deg: 0}
ramp_program: {type: steps, steps: [[0, 17]]}
x_des: {steps: [[0, 12], [0.8, 13]]}
controller: {mode: integral, ki_deg_per_in_s: 1.5, start_s: 0.6}
measurement: {method: rise_50}
