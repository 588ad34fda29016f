# Regression run: Disturbance I (the hole, 0.1 in, opens at 1.5 s) rejected by the scheduled LQG at x_Des 13 in,
# with the model errors of a campaign corner (the believed gain 20 % low, tau 20 % high, the delay 5 samples long).
name: regress-lqg-hole
seed: 23
duration_s: 3.0
run_sequence: {tare_s: 0.5, tare_deg: 0}
ramp_program: {type: steps, steps: [[0, 16]]}
x_des: {steps: [[0, 13]]}
controller:
  mode: stack
  start_s: 0.8
  file: controller_lqg.yaml
  model_error: {gain_scale: 0.8, tau_scale: 1.2, delay_offset_samples: 5}
measurement: {method: rise_50, no_crossing_in: 19.0, at_first_station_in: 1.5, min_rise_ratio: 1.6}
disturbances: {hole: {open_s: 1.5, diameter_in: 0.1}}
