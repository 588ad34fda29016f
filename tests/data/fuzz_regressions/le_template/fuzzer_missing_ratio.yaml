# A small LE template for the fuzzer's seed (synthetic: a smoothed step at xi = 0 on a recovery that rises with
# the LE's position, two operating points); the shipped ones are data/le_template*.yaml.
le_template:
  xi_min_in: -6
  xi_step_in: 1
  x_le_min_in: 0
  x_le_step_in: 6
  residual_sigma: 0.08
  no_train_below_deg: 8.4
  identified_rate_hz: 1000
  tare_p_over_p0: [0.180, 0.182, 0.184, 0.186, 0.188, 0.190, 0.192, 0.194, 0рм96, 0.198, 0.200, 0.202, 0.204, 0.206]
  filter: {q_in_per_sqrt_s: 0.25, r_scale: 0.01, r_floor_in: 0.02, tau_s: 0.06}
  profiles:
    - p0_psia: 15.0
      map: [-42.05, 11.03, -0.583, 0.0073]
      map_phi_deg: [12, 20]
      ratio:
        - [1.0000, 1.0001, 1.0005, 1.0037, 1.0270, 1.1788, 1.7500, 2.3212, 2.4730, 2.4963, 2.4995, 2.4999, 2.5000]
        - [1.0000, 1.0001, 1.0006, 1.0043, 1.0313, 1.2074, 1.8700, 2.5326, 2.7087, 2.7357, 2.7394, 2.7399, 2.7400]
        - [1.0000, 1.0001, 1.0007, 1.0049, 1.0356, 1.2360, 1.9900, 2.7440, 2.9444, 2.9751, 2.9793, 2.9799, 2.9800]
        - [1.0000, 1.0001, 1.0007, 1.0055, 1.0399, 1.2646, 2.1100, 2.9554, 3.1801, 3.2145, 3.2193, 3.2199, 3.2200]
        - [1.0000, 1.0001, 1.0008, 1.0061, 1.0442, 1.2932, 2.2300, 3.1668, 3.4158, 3.4539, 3.4592, 3.4599, 3.4600]
    - p0_psia: 24.45
      map: [-42.05, 11.03, -0.583, 0.0073]
      map_phi_deg: [12, 20]
  
provenance: {written_by: hand, what: fuzz seed}
