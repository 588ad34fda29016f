# The dissertation's control model (a test fixture in MODEL.yaml form): the combined static map Eq 5.19, its
# inverse Eq 5.23 and the high-Re ramp ARX Eq 5.26 (Ch V), from which Ch VI designs K_DB (Eq 6.30) and the
# observers (Eq 6.32).
format: stc-model-1
sample_time_s: 0.001
input: {name: phi_meas, unit: deg}
output: {name: x_meas, unit: in}
static:
  coefficients: [-58.0210, 14.9685, -0.8990, 0.0152]
  input_range: [9, 21]
  method: regress
inverse:
  coefficients: [20.6700, -0.3667, 0.0150, -0.0010]
dynamic:
  type: arx
  na: 2
  nb: 2
  nk: 1
  terms: [y(k-1), y(k-2), u(k-1), u(k-2)]
  coefficients: [0.6725, 0.3018, 0.2623, -0.2361]
provenance:
  data: []
  validation_data: []
  output_source: Hutzler 2011, Eq 5.19, 5.23, 5.26
  t_start_s: 0
  t_end_s: 0
  samples: 0
  metrics: {}
  stc_version: ""
  git_revision: ""
