# Real time at 10 kHz (BENCHMARKS.md, "Plant speed"): run 4.9's ramp steps repeated, 60 s, paced by
# CLOCK_MONOTONIC at SCHED_FIFO 80 with the memory locked. Run with validation/speed/realtime.py.
name: rt-10khz
description: "run 4.9's steps 17.5, 19 deg repeated, 60 s paced at 10 kHz"
seed: 409
duration_s: 60.0
sample_rate_hz: 10000
operating_point: {p0_psia: 24.45, t0_R: 520}
run_sequence: {tare_s: 2.0, tare_deg: 0}
ramp_program:
  type: steps
  steps: [[0, 17.5], [3, 19], [6, 17.5], [9, 19], [15, 17.5], [21, 19], [27, 17.5], [33, 19], [39, 17.5], [45, 19], [51, 17.5]]
measurement: {method: rise_50}
loop: {clock: realtime}
realtime: {fifo_priority: 80, lock_memory: true}
