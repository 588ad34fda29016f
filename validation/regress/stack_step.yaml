# Regression run: the Ch VI control stack (rig variant, controller.yaml: the plant's Re 7.0 controller) on the quasi-1D plant, x_Des 12 -> 14 in.
name: regress-stack-step
seed: 22
duration_s: 3.0
run_sequence: {tare_s: 0.5, tare_deg: 0}
ramp_program: {type: steps, steps: [[0, 17]]}
x_des: {steps: [[0, 12], [1.5, 14]]}
controller: {mode: stack, start_s: 0.8, file: controller.yaml}
measurement: {method: rise_50}
noise: {throat_sigma: 0, transducers: false}   # noise off: the metrics show the loop's own dynamics
