# stc identification model (stc identify): a Hammerstein model u_NL = static(v), y = dynamic(u_NL)
format: stc-model-1
sample_time_s: 0.001
input:
  name: phi
  unit: deg
output:
  name: x_le
  unit: in
static:
  coefficients:  # u_NL = c0 + c1 v + c2 v^2 + ...
    [-268.67214660296736, 50.21241273493945, -2.830580746833537, 0.050077047576765225]
  input_range: [16.01941158450591, 20.02426448063234]
  method: two-stage
inverse:
  coefficients:  # v = d0 + d1 u_NL + d2 u_NL^2 + ... (regressed separately)
    [21.630050063867994, -0.482658980307342, 0.02181066169401834, -0.0009451940859831661]
dynamic:
  type: arx
  na: 2
  nb: 2
  nk: 1
  terms:  # y(k) = sum of coefficient * term; y output, u = u_NL
    [y(k-1), y(k-2), u(k-1), u(k-2)]
  coefficients: [1.9787709553588035, -0.9788715493070949, 0.015606941371910698, -0.015506347423619381]
  ci95:  # 95 % half-widths
    [0.000779901954489372, 0.0007674217170421301, 1.971649546648232e-05, 2.545007769084015e-05]
  dominant_pole: 0.992860263399891
  dc_gain: 1
provenance:
  data:
    - path: build/default/reduced/aprbs.h5
      hash: fnv1a64:f3fd9e494f2ac1db
  validation_data:
    []
  output_source: truth/x_le_in (the plant's LE)
  t_start_s: 0.5
  t_end_s: -1
  samples: 29501
  metrics:  # horizon: 1 one-step, 0 free run (simulation)
    estimation_one_step: {horizon: 1, samples: 29499, e_rms: 0.00018523344186153722, bias: 5.104644461134538e-06, fit_percent: 99.99330857676387}
    estimation_simulation: {horizon: 0, samples: 29499, e_rms: 0.1507502297154418, bias: 0.050925246603933674, fit_percent: 94.55425769864482}
  stc_version: 0.1.0
  git_revision: 530f399cb537
