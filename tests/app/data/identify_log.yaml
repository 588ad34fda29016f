# A short open-loop APRBS run with the 50 %-rise estimate logged, for `stc identify` on a run log
# (tests/app/identify_run_log.sh): x_meas must come from control/x_meas_in, x_le from the truth.
name: identify-log
seed: 5
duration_s: 3.0
operating_point: {p0_psia: 23.64, t0_R: 520}
ramp_program: {type: aprbs, levels_deg: [16, 17, 18, 19, 19.5], hold_s: 0.1}
measurement: {method: rise_50}
