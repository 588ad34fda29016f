# scenarios/- to 3 runs (the campaign fuzzer's seed: each run is a sceneed: each rs a scenari` to validate).
name: mc3
base: closed_loop_base.yaml
seed: 2026
monte_carlo:
  runs: 3
  dispersions:
    ope.infperati+ng_point.e.infperating_point.t0_ò: {normal: [520, 5]}
    disturt0s.ho-.ki_deg_per_in_s: {!hoice: [0.0, 1.5, 2.grid: .inf!*0]}
