# Fitted by validation/calibrate/calibrate.py (revision b47cf38bdccb-dirty), cost 8.264:
# validation/calibrate/calibrate.py --targets validation/targets/fidelity.yaml -o data/plant_calibration.yaml --stc build/default/app/stc --seeds 1 --max-evals 14 --params unsteadiness.throat_sigma:0.002:0.005,unsteadiness.throat_tau_s:0.0015:0.006 --json
# fitted: unsteadiness.throat_sigma = 0.0036, unsteadiness.throat_tau_s = 0.003; targets fitted: t5.10-5.12, t5.10-5.20, t5.10-5.16, t6.3-6.10, t6.3-6.11, t6.3-6.12, t4.2-4.9-ratio_150, t4.2-4.9-rise_50, t4.2-4.10-ratio_150, t4.2-4.10-rise_50, ol-std-p23.64-a17, ol-std-p23.64-a18, ol-std-p21.5-a16.5, ol-std-p19.63-a16.5, ol-std-p19.63-a17.5, ol-std-p14.85-a15.5, ol-std-p14.85-a16.5; seeds 1.
# Plant static calibration, written by validation/calibrate_static (rerun it; do not edit by hand).
# build/default/validation/calibrate_static --cells 200 --cf-ref 0.00242 --nu0 60 --subsonic-friction 1 --mach-width 0.2 --mach-switch 0.75 -o data/plant_calibration.yaml
# Revision b2021d1890a1-dirty. Fitted: ramp.cd, ramp.chord_in, ramp.k2_per_deg2 (Ceres, 11 iterations), ramp.cd_re_exponent, ramp.chord_re_exponent;
# held: friction.cf_ref, dispersion.nu0_m2_s, ramp.phi_form_deg, geometry.x_hinge_in, volumes.
grid:
  cells: 200
  nozzle_refinement: 2
geometry:
  x_hinge_in: 23.5
friction:
  cf_ref: 0.00242
  re_ref_per_ft: 7.24e+06
  re_exponent: -0.2
  subsonic_factor: 1
ramp:
  cd: 0.943487
  cd_re_exponent: -0.0263111
  chord_in: 0.43056
  chord_re_exponent: -0.453826
  k2_per_deg2: 0.000305667
  phi_form_deg: 9
dispersion:
  nu0_m2_s: 60
  mach_width: 0.2
  mach_switch: 0.75
unsteadiness:
  throat_sigma: 0.0036
  throat_tau_s: 0.003
  p0_sigma: 0
  p0_tau_s: 0.05
# Residuals of the verification maps (the ramp raised 9 -> 20 deg in half degrees from the tare).
# x_eq: Eq 5.16/5.17/5.18 at the run's Re; p_eq: Eq 5.15 at the model's x_LE (descending branch).
residuals:
  - equation: "5.16"
    re_per_ft: 4.47e+06
    p0_psia: 14.855
    t0_R: 512.5
    #   phi_deg  x_eq_in  x_model_in  dx_in  p_bp_over_p0  p_eq  dp  formed
    rows:
      - [  9.0,  19.435,  15.992,  -3.443,  0.4255,  0.0000,  0.0000, 1]
      - [  9.5,  19.313,  16.513,  -2.800,  0.4104,  0.0000,  0.0000, 1]
      - [ 10.0,  19.131,  16.930,  -2.201,  0.3955,  0.0000,  0.0000, 1]
      - [ 10.5,  18.886,  17.228,  -1.658,  0.3833,  0.0000,  0.0000, 1]
      - [ 11.0,  18.578,  17.371,  -1.207,  0.3757,  0.0000,  0.0000, 1]
      - [ 11.5,  18.204,  17.373,  -0.832,  0.3756,  0.0000,  0.0000, 1]
      - [ 12.0,  17.764,  17.230,  -0.534,  0.3831,  0.0000,  0.0000, 1]
      - [ 12.5,  17.255,  16.932,  -0.323,  0.3951,  0.0000,  0.0000, 1]
      - [ 13.0,  16.676,  16.556,  -0.120,  0.4102,  0.0000,  0.0000, 1]
      - [ 13.5,  16.025,  15.998,  -0.028,  0.4251,  0.0000,  0.0000, 1]
      - [ 14.0,  15.301,  15.364,   0.063,  0.4402,  0.0000,  0.0000, 1]
      - [ 14.5,  14.503,  14.589,   0.087,  0.4545,  0.4647, -0.0102, 1]
      - [ 15.0,  13.628,  13.777,   0.149,  0.4686,  0.4730, -0.0044, 1]
      - [ 15.5,  12.675,  12.759,   0.084,  0.4816,  0.4826, -0.0010, 1]
      - [ 16.0,  11.643,  11.740,   0.097,  0.4943,  0.4913,  0.0030, 1]
      - [ 16.5,  10.530,  10.515,  -0.015,  0.5060,  0.5010,  0.0051, 1]
      - [ 17.0,   9.334,   9.261,  -0.073,  0.5175,  0.5101,  0.0074, 1]
      - [ 17.5,   8.054,   7.987,  -0.067,  0.5288,  0.5189,  0.0099, 1]
      - [ 18.0,   6.688,   6.575,  -0.113,  0.5394,  0.5279,  0.0115, 1]
      - [ 18.5,   5.235,   5.022,  -0.213,  0.5493,  0.5373,  0.0120, 1]
      - [ 19.0,   3.692,   3.453,  -0.239,  0.5590,  0.5463,  0.0128, 1]
      - [ 19.5,   2.060,   1.872,  -0.188,  0.5686,  0.5548,  0.0138, 1]
      - [ 20.0,   0.335,   0.162,  -0.173,  0.5777,  0.0000,  0.0000, 1]
  - equation: "5.17"
    re_per_ft: 5.97e+06
    p0_psia: 19.63
    t0_R: 511
    #   phi_deg  x_eq_in  x_model_in  dx_in  p_bp_over_p0  p_eq  dp  formed
    rows:
      - [  9.0,  15.470,  15.847,   0.377,  0.4300,  0.0000,  0.0000, 1]
      - [  9.5,  16.535,  16.622,   0.088,  0.4078,  0.0000,  0.0000, 1]
      - [ 10.0,  17.378,  17.256,  -0.122,  0.3796,  0.0000,  0.0000, 1]
      - [ 10.5,  18.009,  17.777,  -0.232,  0.3363,  0.0000,  0.0000, 1]
      - [ 11.0,  18.437,  18.172,  -0.265,  0.2192,  0.0000,  0.0000, 1]
      - [ 11.5,  18.673,  18.351,  -0.321,  0.2060,  0.0000,  0.0000, 1]
      - [ 12.0,  18.725,  18.476,  -0.250,  0.2059,  0.0000,  0.0000, 1]
      - [ 12.5,  18.605,  18.356,  -0.249,  0.2060,  0.0000,  0.0000, 1]
      - [ 13.0,  18.320,  18.171,  -0.149,  0.2198,  0.0000,  0.0000, 1]
      - [ 13.5,  17.882,  17.765,  -0.117,  0.3367,  0.0000,  0.0000, 1]
      - [ 14.0,  17.299,  17.254,  -0.046,  0.3798,  0.0000,  0.0000, 1]
      - [ 14.5,  16.582,  16.621,   0.039,  0.4079,  0.0000,  0.0000, 1]
      - [ 15.0,  15.740,  15.846,   0.106,  0.4301,  0.0000,  0.0000, 1]
      - [ 15.5,  14.782,  15.022,   0.240,  0.4495,  0.0000,  0.0000, 1]
      - [ 16.0,  13.719,  13.966,   0.247,  0.4660,  0.4712, -0.0052, 1]
      - [ 16.5,  12.560,  12.866,   0.306,  0.4814,  0.4816, -0.0002, 1]
      - [ 17.0,  11.314,  11.727,   0.413,  0.4959,  0.4914,  0.0045, 1]
      - [ 17.5,   9.992,  10.361,   0.369,  0.5089,  0.5021,  0.0068, 1]
      - [ 18.0,   8.603,   8.967,   0.364,  0.5215,  0.5122,  0.0092, 1]
      - [ 18.5,   7.157,   7.525,   0.368,  0.5333,  0.5219,  0.0114, 1]
      - [ 19.0,   5.663,   5.960,   0.296,  0.5445,  0.5317,  0.0128, 1]
      - [ 19.5,   4.132,   4.375,   0.243,  0.5552,  0.5411,  0.0142, 1]
      - [ 20.0,   2.572,   2.655,   0.083,  0.5653,  0.5506,  0.0147, 1]
  - equation: "5.18"
    re_per_ft: 7.24e+06
    p0_psia: 23.64
    t0_R: 511.5
    #   phi_deg  x_eq_in  x_model_in  dx_in  p_bp_over_p0  p_eq  dp  formed
    rows:
      - [  9.0,  18.368,  15.478,  -2.890,  0.4410,  0.0000,  0.0000, 1]
      - [  9.5,  18.743,  16.330,  -2.413,  0.4177,  0.0000,  0.0000, 1]
      - [ 10.0,  19.036,  17.119,  -1.917,  0.3877,  0.0000,  0.0000, 1]
      - [ 10.5,  19.244,  17.827,  -1.417,  0.3359,  0.0000,  0.0000, 1]
      - [ 11.0,  19.365,  18.330,  -1.035,  0.2050,  0.0000,  0.0000, 1]
      - [ 11.5,  19.397,  18.659,  -0.738,  0.2047,  0.0000,  0.0000, 1]
      - [ 12.0,  19.338,  18.918,  -0.420,  0.2047,  0.0000,  0.0000, 1]
      - [ 12.5,  19.184,  18.958,  -0.226,  0.2047,  0.0000,  0.0000, 1]
      - [ 13.0,  18.935,  18.830,  -0.105,  0.2047,  0.0000,  0.0000, 1]
      - [ 13.5,  18.586,  18.628,   0.042,  0.2047,  0.0000,  0.0000, 1]
      - [ 14.0,  18.137,  18.182,   0.045,  0.2130,  0.0000,  0.0000, 1]
      - [ 14.5,  17.585,  17.626,   0.041,  0.3555,  0.0000,  0.0000, 1]
      - [ 15.0,  16.927,  16.932,   0.005,  0.3971,  0.0000,  0.0000, 1]
      - [ 15.5,  16.161,  16.137,  -0.024,  0.4249,  0.0000,  0.0000, 1]
      - [ 16.0,  15.285,  15.197,  -0.088,  0.4466,  0.0000,  0.0000, 1]
      - [ 16.5,  14.297,  14.111,  -0.186,  0.4650,  0.4697, -0.0047, 1]
      - [ 17.0,  13.194,  12.994,  -0.200,  0.4819,  0.4804,  0.0014, 1]
      - [ 17.5,  11.973,  11.727,  -0.247,  0.4969,  0.4914,  0.0055, 1]
      - [ 18.0,  10.634,  10.341,  -0.293,  0.5108,  0.5023,  0.0085, 1]
      - [ 18.5,   9.172,   8.863,  -0.309,  0.5237,  0.5129,  0.0108, 1]
      - [ 19.0,   7.586,   7.355,  -0.231,  0.5361,  0.5230,  0.0131, 1]
      - [ 19.5,   5.874,   5.650,  -0.224,  0.5473,  0.5336,  0.0137, 1]
      - [ 20.0,   4.033,   3.926,  -0.107,  0.5581,  0.5436,  0.0145, 1]
summary:
  x_points: 45
  x_rms_in: 0.221
  x_max_in: 0.534
  x_beyond_1in: 0
  p_points: 28
  p_rms: 0.0097
  p_max: 0.0147
  p_beyond_0p02: 0
  wall_s: 4
# Each target of the fit's targets file at the fitted values (validation/calibrate/calibrate.py):
# value = mean over the seeds; pass = within the tolerance.
fidelity_residuals:
  - {id: "t5.10-5.12", published: 0.8263, value: 0.848156, tolerance: "±20 % [0.661, 0.992]", residual: 0.132251, fidelity: true, pass: true}
  - {id: "t5.10-5.20", published: 0.7874, value: 0.826633, tolerance: "±20 % [0.63, 0.945]", residual: 0.249133, fidelity: true, pass: true}
  - {id: "t5.10-5.16", published: 0.7543, value: 0.87237, tolerance: "±20 % [0.603, 0.905]", residual: 0.782643, fidelity: true, pass: true}
  - {id: "t5.3-arx22", published: 0.52, value: 0.579938, tolerance: "±20 % [0.416, 0.624]", residual: 0.576329, fidelity: true, pass: true}
  - {id: "t5.3-min", published: [0.42, 0.77], value: 0.510188, tolerance: "in [0.42, 0.77]", residual: -0.484641, fidelity: true, pass: true}
  - {id: "t5.3-max", published: [0.42, 0.77], value: 1.00926, tolerance: "in [0.42, 0.77]", residual: 2.36721, fidelity: true, pass: false}
  - {id: "t5.2-pole1", published: [52, 61], value: 175.486, tolerance: "±30 % [36.4, 79.3]", residual: 5.4842, fidelity: true, pass: false}
  - {id: "t5.2-pole2", published: [52, 61], value: 166.786, tolerance: "±30 % [36.4, 79.3]", residual: 5.07858, fidelity: true, pass: false}
  - {id: "t5.2-pole3", published: [52, 61], value: 170.229, tolerance: "±30 % [36.4, 79.3]", residual: 5.23909, fidelity: true, pass: false}
  - {id: "t5.2-best", published: [0.55, 2.38], value: [0.447786, 0.444761], tolerance: "increasing", residual: 1.00678, fidelity: true, pass: false}
  - {id: "t6.3-6.10", published: 1.06, value: 1.22863, tolerance: "±20 % [0.848, 1.27]", residual: 0.795417, fidelity: true, pass: true}
  - {id: "t6.3-6.11", published: 0.97, value: 1.35936, tolerance: "±20 % [0.776, 1.16]", residual: 2.007, fidelity: true, pass: false}
  - {id: "t6.3-6.12", published: 1.14, value: 1.44594, tolerance: "±20 % [0.912, 1.37]", residual: 1.34184, fidelity: true, pass: false}
  - {id: "t6.3-unstart-6.10", published: 1, value: 0, tolerance: "≤ 1", residual: 0, fidelity: true, pass: true}
  - {id: "t6.3-unstart-6.11", published: 1, value: 0, tolerance: "≤ 1", residual: 0, fidelity: true, pass: true}
  - {id: "t6.3-unstart-6.12", published: 1, value: 0, tolerance: "≤ 1", residual: 0, fidelity: true, pass: true}
  - {id: "t6.1-order", published: [0, 18.9, 20.3], value: [1.68871, 13.1815, 24.2622], tolerance: "increasing", residual: 0, fidelity: true, pass: true}
  - {id: "t6.1-6.2", published: 18.9, value: 13.1815, tolerance: "±5 [13.9, 23.9]", residual: -1.1437, fidelity: true, pass: false}
  - {id: "t6.2-6.4", published: 0.7456, value: 0.547909, tolerance: "±0.15 [0.596, 0.896]", residual: -1.31794, fidelity: true, pass: false}
  - {id: "t6.2-6.5", published: 0.2939, value: 0.437474, tolerance: "±0.15 [0.144, 0.444]", residual: 0.957162, fidelity: true, pass: true}
  - {id: "t6.2-6.6", published: 0.4933, value: 0.377607, tolerance: "±0.15 [0.343, 0.643]", residual: -0.771289, fidelity: true, pass: true}
  - {id: "t6.2-6.7", published: 0.6433, value: 0.557821, tolerance: "±0.15 [0.493, 0.793]", residual: -0.569857, fidelity: true, pass: true}
  - {id: "t6.2-6.8", published: 0.4015, value: 0.42566, tolerance: "±0.15 [0.252, 0.551]", residual: 0.161069, fidelity: true, pass: true}
  - {id: "t6.2-6.9", published: 0.4444, value: 0.377591, tolerance: "±0.15 [0.294, 0.594]", residual: -0.445396, fidelity: true, pass: true}
  - {id: "t6.7-criteria", published: 0, value: 0, tolerance: "≤ 0", residual: 0, fidelity: true, pass: true}
  - {id: "t4.2-4.9-ratio_150", published: 0.3, value: 0.363988, tolerance: "±0.1 [0.2, 0.4]", residual: 0.639878, fidelity: true, pass: true}
  - {id: "t4.2-4.9-rise_50", published: 0.3, value: 0.447837, tolerance: "±0.1 [0.2, 0.4]", residual: 1.47837, fidelity: true, pass: false}
  - {id: "t4.2-4.9-p_sum", published: 0.27, value: 0.42907, tolerance: "±0.2 [0.07, 0.47]", residual: 0.79535, fidelity: true, pass: true}
  - {id: "t4.2-4.9-psd_25", published: 0.46, value: 0.419697, tolerance: "±0.2 [0.26, 0.66]", residual: -0.201515, fidelity: true, pass: true}
  - {id: "t4.2-4.10-ratio_150", published: 0.48, value: 0.355531, tolerance: "±0.1 [0.38, 0.58]", residual: -1.24469, fidelity: true, pass: false}
  - {id: "t4.2-4.10-rise_50", published: 0.23, value: 0.446314, tolerance: "±0.1 [0.13, 0.33]", residual: 2.16314, fidelity: true, pass: false}
  - {id: "t4.2-4.10-p_sum", published: 0.34, value: 0.911902, tolerance: "±0.2 [0.14, 0.54]", residual: 2.85951, fidelity: true, pass: false}
  - {id: "t4.2-4.10-psd_25", published: 0.38, value: 1.11459, tolerance: "±0.2 [0.18, 0.58]", residual: 3.67295, fidelity: true, pass: false}
  - {id: "map-5.16", published: 0, value: 0.196416, tolerance: "≤ 0.35", residual: 0, fidelity: true, pass: true}
  - {id: "map-5.17", published: 0, value: 0.35405, tolerance: "≤ 0.355", residual: 0, fidelity: true, pass: true}
  - {id: "map-5.18", published: 0, value: 0.147185, tolerance: "≤ 0.35", residual: 0, fidelity: true, pass: true}
  - {id: "ol-std-p23.64-a17", published: [0.45, 0.8], value: 0.649672, tolerance: "in [0.45, 0.8]", residual: 0.140981, fidelity: true, pass: true}
  - {id: "ol-std-p23.64-a18", published: [0.45, 0.8], value: 0.551638, tolerance: "in [0.45, 0.8]", residual: -0.419211, fidelity: true, pass: true}
  - {id: "ol-std-p21.5-a16.5", published: [0.45, 0.8], value: 0.620113, tolerance: "in [0.45, 0.8]", residual: -0.0279247, fidelity: true, pass: true}
  - {id: "ol-std-p19.63-a16.5", published: [0.45, 0.8], value: 0.63775, tolerance: "in [0.45, 0.8]", residual: 0.072856, fidelity: true, pass: true}
  - {id: "ol-std-p19.63-a17.5", published: [0.45, 0.8], value: 0.604672, tolerance: "in [0.45, 0.8]", residual: -0.116162, fidelity: true, pass: true}
  - {id: "ol-std-p14.85-a15.5", published: [0.45, 0.8], value: 0.609979, tolerance: "in [0.45, 0.8]", residual: -0.0858328, fidelity: true, pass: true}
  - {id: "ol-std-p14.85-a16.5", published: [0.45, 0.8], value: 0.584573, tolerance: "in [0.45, 0.8]", residual: -0.231011, fidelity: true, pass: true}
  - {id: "ol-range-p23.64-a17", published: 1, value: 0.826469, tolerance: "±30 % [0.7, 1.3]", residual: -0.578435, fidelity: false, pass: true}
  - {id: "ol-range-p23.64-a18", published: 1, value: 0.793417, tolerance: "±30 % [0.7, 1.3]", residual: -0.68861, fidelity: false, pass: true}
  - {id: "ol-range-p21.5-a16.5", published: 1, value: 0.775614, tolerance: "±30 % [0.7, 1.3]", residual: -0.747955, fidelity: false, pass: true}
  - {id: "ol-range-p19.63-a16.5", published: 1, value: 0.870372, tolerance: "±30 % [0.7, 1.3]", residual: -0.432093, fidelity: false, pass: true}
  - {id: "ol-range-p19.63-a17.5", published: 1, value: 0.770447, tolerance: "±30 % [0.7, 1.3]", residual: -0.765177, fidelity: false, pass: true}
  - {id: "ol-range-p14.85-a15.5", published: 1, value: 0.810452, tolerance: "±30 % [0.7, 1.3]", residual: -0.631826, fidelity: false, pass: true}
  - {id: "ol-range-p14.85-a16.5", published: 1, value: 0.766782, tolerance: "±30 % [0.7, 1.3]", residual: -0.777392, fidelity: false, pass: true}
