# stc identification model (stc identify): a Hammerstein model u_NL = static(v), y = dynamic(u_NL)
format: stc-model-1
sample_time_s: 0.001
input:
  name: phi
  unit: deg
output:
  name: x_meas
  unit: in
static:
  coefficients:  # u_NL = c0 + c1 v + c2 v^2 + ...
    [-365.04067866680055, 66.17459449368289, -3.720013900915746, 0.06675581433993012]
  input_range: [16.01941158450591, 20.02426448063234]
  method: two-stage
inverse:
  coefficients:  # v = d0 + d1 u_NL + d2 u_NL^2 + ... (regressed separately)
    [22.378519355408407, -0.681176277344484, 0.041237800311325186, -0.001630755853983619]
dynamic:
  type: arx
  na: 2
  nb: 2
  nk: 1
  terms:  # y(k) = sum of coefficient * term; y output, u = u_NL
    [y(k-1), y(k-2), u(k-1), u(k-2)]
  coefficients: [1.9765020795100494, -0.976657901388864, 0.0167379745749512, -0.016582152696136623]
  ci95:  # 95 % half-widths
    [0.0009919953620395885, 0.0009747498656861155, 4.8349801631805384e-05, 5.845180931165213e-05]
  dominant_pole: 0.9882600373327174
  dc_gain: 1
provenance:
  data:
    - path: build/default/reduced/aprbs.h5
      hash: fnv1a64:018f1e0bccb7d0bf
  validation_data:
    []
  output_source: "truth/x_le_in (this log has no LE estimate: the plant's LE stands in for x_Meas)"
  t_start_s: 0.5
  t_end_s: -1
  samples: 29501
  metrics:  # horizon: 1 one-step, 0 free run (simulation)
    estimation_one_step: {horizon: 1, samples: 29499, e_rms: 0.00038452215364210456, bias: -3.0616298348201486e-06, fit_percent: 99.98612328072369}
    estimation_simulation: {horizon: 0, samples: 29499, e_rms: 0.1963718577985185, bias: -0.017896946458444148, fit_percent: 92.91328960209809}
  stc_version: 0.1.0
  git_revision: b47cf38bdccb-dirty
