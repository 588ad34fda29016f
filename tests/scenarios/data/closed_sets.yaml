# Closed loop (the integral stand-in on x_Meas) in sets of 20 with the set-boundary glitch: the commands
# depend on every reading, so replaying the log must reproduce them bit for bit.
name: closed-sets
seed: 7
duration_s: 0.6
samples_per_set: 20
set_boundary_glitch: true
run_sequence: {tare_s: 0.1}
ramp_program:
  type: steps
  steps: [[0, 17]]
x_des:
  steps: [[0, 12], [0.3, 10]]
controller: {mode: integral, ki_deg_per_in_s: 3, start_s: 0.2}
measurement: {method: rise_50}
