# 8 Monte Carlo runs (the sweep equivalence test: threads, shards, MPI ranks, one run alone).
name: small-mc
base: short_base.yaml
seed: 11
monte_carlo:
  runs: 8
  dispersions:
    operating_point.p0_psia: {uniform: [22.5, 24.5]}
    disturbances.hole.open_s: {uniform: [0.7, 1.0]}
    controller.ki_deg_per_in_s: {choice: [1.0, 2.0]}
