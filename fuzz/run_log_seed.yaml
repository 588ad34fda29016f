# The scenario of the run-log fuzzer's seed (fuzz/corpus/run_log/open_loop_100ms.h5), which is rewritten with
#   build/default/app/stc run fuzz/run_log_seed.yaml -o fuzz/corpus/run_log/open_loop_100ms.h5
# 100 samples keep the file small (46 kB, most of it the log's metadata) while every dataset of the run log is
# there and `stc measure --from-s 0.03` reaches its estimators.
name: fuzz-seed
description: "a 100 ms open-loop run: a short tare, a ramp step, x_Meas logged (the run-log fuzzer's seed)"
seed: 1
duration_s: 0.1
sample_rate_hz: 1000
operating_point: {p0_psia: 23.64, t0_R: 520}
run_sequence: {tare_s: 0.02, tare_deg: 0}
ramp_program:
  type: steps
  steps: [[0, 17], [0.02, 19]]
measurement: {method: rise_50}
