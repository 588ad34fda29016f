# Unstart protection (docs/physics.md §7): a disturbance larger than the loop can reject. At Re 4.5e6/ft
# with the LE held at x_Des 6 in, a 0.3 in hole opens at 6 s (the 0.1 in of runs 6.17-6.24 moves the LE
# ~1-2 in; this one unstarts it; 0.5 in keeps the duct unstarted even with the ramp flat, 0.4 in restarts it with
# a train standing at ~13 in on the hole alone). The detector (station 1 above 1.5x its tare for 250 samples; its x_Meas test,
# x_Meas < 0.5 in, does not fire with at_first_station_in 1.5) latches the safe angle; the ramp retracts and the duct restarts. The run
# goes on to its end so that the restart is in the log.
name: unstart-protect
family: "protection"
description: "a 0.3 in hole at x_Des 6 in unstarts the duct; the stack retracts the ramp and the duct restarts"
seed: 9001
duration_s: 10.0
operating_point: {p0_psia: 14.8, t0_R: 515}
run_sequence: {tare_s: 2.0, tare_deg: 0}
ramp_program:
  type: steps
  steps: [[0, 17]]
x_des:
  steps: [[0, 6]]
controller: {mode: stack, file: controllers/plant_re4.5.yaml, start_s: 3.0}
measurement: {method: rise_50, no_crossing_in: 19.0, at_first_station_in: 1.5, min_rise_ratio: 1.6}
disturbances:
  hole: {open_s: 6.0, diameter_in: 0.3}
