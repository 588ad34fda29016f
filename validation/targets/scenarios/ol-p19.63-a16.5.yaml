# Open-loop LE unsteadiness at a fixed angle (fidelity target, validation/targets/fidelity.yaml; Fig 4.8, §4.1):
# 2 s tare at 0 deg, then the step to 16.5 deg, held; the statistics use truth/x_le_in over the last 15 s
# (from 0.5 s after the step). Not a dissertation run; P0 is one of Table 5.1's Re bands or between them.
name: ol-p19.63-a16.5
description: "open loop, P0 19.63 psia, T0 515 R, ramp 16.5 deg after a 2 s tare"
seed: 9104
duration_s: 17.5
operating_point: {p0_psia: 19.63, t0_R: 515}
run_sequence: {tare_s: 2.0, tare_deg: 0}
ramp_program:
  type: steps
  steps: [[0, 16.5]]
measurement: {method: rise_50}
