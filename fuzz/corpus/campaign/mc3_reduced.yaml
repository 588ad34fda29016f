# scenarios/campaigns/mc100_reduced.yaml cut to 3 runs (the campaign fuzzer's seed).
name: mc3-reduced
base: closed_loop_base.yaml
seed: 2026
overrides: {plant.model: reduced}
monte_carlo:
  runs: 3
  dispersions:
    operating_point.p0_psia: {uniform: [22.0, 25.0]}
    operating_point.t0_R: {normal: [520, 5]}
    disturbances.hole.open_s: {uniform: [2.5, 3.5]}
    disturbances.hole.diameter_in: {uniform: [0.1, 0.25]}
    controller.ki_deg_per_in_s: {choice: [1.0, 1.5, 2.0]}
