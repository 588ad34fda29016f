# Real time at 1 kHz (BENCHMARKS.md, "Plant speed"): run 6.12's schedule with 7 s dwells, 60 s, paced by
# CLOCK_MONOTONIC at SCHED_FIFO 80 with the memory locked. Run with validation/speed/realtime.py.
name: rt-1khz
description: "run 6.12's x_Des schedule, 7 s dwells, 60 s paced at 1 kHz"
seed: 612
duration_s: 60.0
operating_point: {p0_psia: 22.85, t0_R: 515}
run_sequence: {tare_s: 2.0, tare_deg: 0}
ramp_program:
  type: steps
  steps: [[0, 17]]
x_des:
  schedule_in: [4, 8, 6, 12, 10, 16, 14, 18]
  start_s: 3.0
  dwell_s: 7.0
controller: {mode: stack, file: ../../scenarios/library/controllers/plant_re7.0.yaml, start_s: 3.0}
measurement: {method: rise_50, no_crossing_in: 19.0, at_first_station_in: 1.5, min_rise_ratio: 1.6}
loop: {clock: realtime}
realtime: {fifo_priority: 80, lock_memory: true}
