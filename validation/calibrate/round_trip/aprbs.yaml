# Round trip of `stc calibrate --logs`: a rig's identification run — the tare, then App D's APRBS over the
# angles that keep the LE in the array (18.5-20.5 deg: 14.5 -> 5 in on this rig).
name: rt-aprbs
seed: 52
duration_s: 22.0
sample_rate_hz: 1000
operating_point: {p0_psia: 23.6, t0_R: 520}
run_sequence: {tare_s: 2.0, tare_deg: 0}
ramp_program: {type: aprbs, levels_deg: [18.5, 19, 19.5, 20, 20.5], hold_s: 0.1}
measurement: {method: rise_50}
output: {truth: false}
