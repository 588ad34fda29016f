# Held-out scenario for the reduced plant (validation/reduced/compare_plants.py): nothing here was used to
# identify it. P0 22.5 psia (the maps were taken at 23.64 and 19.6), T0 510 R, ramp steps off the APRBS levels,
# the hole opened at 3.5 s; open loop, noise off.
name: heldout-open-loop
seed: 5
duration_s: 6.0
operating_point: {p0_psia: 22.5, t0_R: 510}
run_sequence: {tare_s: 0.5, tare_deg: 0}
ramp_program: {type: steps, steps: [[0, 17.25], [1.0, 18.75], [2.0, 16.25], [3.0, 18.0]]}
measurement: {method: rise_50}
noise: {throat_sigma: 0, transducers: false}
disturbances: {hole: {open_s: 3.5}}
