# The control stack from a CONTROLLER.yaml written by stc design (the dissertation's model, Eq 6.30/6.32).
name: stack-file
seed: 9
duration_s: 0.6
run_sequence: {tare_s: 0.2}
ramp_program:
  type: steps
  steps: [[0, 17]]
x_des:
  steps: [[0, 12]]
controller: {mode: stack, start_s: 0.3, file: ../../data/controllers/eq6_30.yaml}
measurement: {method: rise_50}
