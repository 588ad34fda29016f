# Control stack configuration, written by stc design (controller/stack/control_stack.hpp).
# The gains under `design` are recomputed from the models on load.
controller:
  variant: rig
  estimator: rise_50
  ki: 0.0075
  delay_samples: 45
  samples_per_set: 1
  phi_min_deg: 11.25
  phi_max_deg: 19.2911704201535
  rate_max_deg_s: 0
  safe_deg: 0
  static_map: [-26.64755278436008, 8.65495703879591, -0.490882116603231, 0.0062503896974031295]
  inverse_map: [21.02216787606532, -0.7829123583807351, 0.06541054063258567, -0.00289768597807816]
  shock_train:
    a: [0.6725, 0.3018]
    b: [0.2623, -0.2361]
  ramp:
    a: [1.6958, -0.7189]
    b: [0.012204, 0.0109]
  unstart:
    p1_over_tare: 1.5
    x_le_min_in: 0.5
    debounce: 250
design:
  k_db: [10.611264339358389, 30.384554616742122, -0.33565685454272165, 2.3682999999999943]
  l_s: [35.68220919345567, 34.6819275279256]
  l_r: [60.376366040449085, 85.02930270068052]
  controllability_condition: 2636.403776151522
  observability_condition_shock_train: 20.101683383370503
  observability_condition_ramp: 2.588441256291347
  model: data/models/plant_re4.5.yaml
  model_hash: fnv1a64:fc0f48abbbde7455
  stc_version: 0.1.0
  git_revision: 593aa56d9e50-dirty
