# A grid: the loop gain against the measurement method, on the same noise seed per cell (per_run_seed false:
# the base scenario's seed), 3 x 2 = 6 runs.
name: grid-gain
base: closed_loop_base.yaml
per_run_seed: false
grid:
  controller.ki_deg_per_in_s: [1.0, 1.5, 2.0]
  measurement.method: [rise_50, p_sum]
