# Closed loop through the Ch VI control stack (the rig variant, inline) in sets of 20 with the set-boundary
# glitch: replaying the log must reproduce its commands bit for bit.
name: stack-sets
seed: 8
duration_s: 0.8
samples_per_set: 20
set_boundary_glitch: true
run_sequence: {tare_s: 0.2}
ramp_program:
  type: steps
  steps: [[0, 17]]
x_des:
  steps: [[0, 12], [0.5, 10]]
controller:
  mode: stack
  start_s: 0.4
  stack: {variant: rig, ki: 0.0075, estimator: rise_50}
measurement: {method: rise_50}
