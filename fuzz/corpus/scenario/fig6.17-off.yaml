# Fig 6.17 (§6.7.2). Disturbance II: P0 lowered by closing the regulator, control off from 5.5 s (the command held), x_Des 15.75 in.
# The dissertation lowered P0 by hand "until there was not enough flow to support a shock train" and gives no
# rate; here P0 falls from 22.85 to 15.5 psia (Re 7.0 -> 4.8e6/ft) over 4 s, smoothsteps between the points.
# controller: the Ch VI stack, variant rig, designed at Re 7.0e6/ft (controllers/plant_re7.0.yaml); the integral
# loop carries the map's change with Re. Its control-on twin is fig6.17-on.yaml; here the loop opens at 5.5 s.
name: fig6.17-off
family: "fig6.17"
description: "Disturbance II: P0 22.85 -> 15.5 psia from 6 to 10 s, control off from 5.5 s (the command held), x_Des 15.75 in"
seed: 6171
duration_s: 13.0
operating_point: {p0_psia: 22.85, t0_R: 515}
run_sequence: {tare_s: 2.0, tare_deg: 0}
ramp_program:
  type: steps
  steps: [[0, 17]]
x_des:
  steps: [[0, 15.75]]
controller: {mode: stack, file: controllers/plant_re7.0.yaml, start_s: 3.0, open_s: 5.5}
measurement: {method: rise_50, no_crossing_in: 19.0, at_first_station_in: 1.5, min_rise_ratio: 1.6}
disturbances:
  p0_profile: [[0, 22.85], [6.0, 22.85], [8.0, 19.2], [10.0, 15.5]]
