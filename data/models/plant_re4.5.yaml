# stc identification model (stc identify): a Hammerstein model u_NL = static(v), y = dynamic(u_NL)
format: stc-model-1
sample_time_s: 0.001
input:
  name: phi_meas
  unit: deg
output:
  name: x_meas
  unit: in
static:
  coefficients:  # u_NL = c0 + c1 v + c2 v^2 + ...
    [-26.64755278436008, 8.65495703879591, -0.490882116603231, 0.0062503896974031295]
  input_range: [11.25, 19.2911704201535]
  method: steady_map
inverse:
  coefficients:  # v = d0 + d1 u_NL + d2 u_NL^2 + ... (regressed separately)
    [21.02216787606532, -0.7829123583807351, 0.06541054063258567, -0.00289768597807816]
dynamic:
  type: arx
  na: 2
  nb: 2
  nk: 1
  terms:  # y(k) = sum of coefficient * term; y output, u = u_NL
    [y(k-1), y(k-2), u(k-1), u(k-2)]
  coefficients: [0.6725, 0.3018, 0.2623, -0.2361]
  dominant_pole: 0
  dc_gain: 0
provenance:
  data:
    - path: data/models/hutzler_eq5_26.yaml
      hash: fnv1a64:fbf128e47986703a
  validation_data:
    []
  output_source: steady truth/x_le_in of `stc plant static-map` at P0 14.800000 psia, T0 515.000000 R; dynamics from data/models/hutzler_eq5_26.yaml
  t_start_s: 0
  t_end_s: 0
  samples: 0
  metrics:  # horizon: 1 one-step, 0 free run (simulation)
    {}
  stc_version: 0.1.0
  git_revision: 593aa56d9e50-dirty
