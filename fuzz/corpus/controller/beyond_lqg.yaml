# Beyond the rig: variant lqg (controller/stack/scheduled_feedback.hpp, docs/results/beyond-the-rig.md).
# Written by validation/beyond/make_controllers.py from the plant's own identification; the gains are
# designed on load (LQR with integral action on the delay-augmented model, steady-state Kalman filter).
controller:
  variant: lqg
  estimator: rise_50
  ki: 0
  delay_samples: 45
  phi_min_deg: 11.400036433133863
  phi_max_deg: 20.345317994682183
  safe_deg: 0
  static_map: [-42.05306198050065, 11.033441619815653, -0.5832776488368833, 0.007305342404543023]
  shock_train: {a: [0.6725, 0.3018], b: [0.2623, -0.2361]}
  ramp: {a: [1.6958, -0.7189], b: [0.012204, 0.0109]}
  unstart: {p1_over_tare: 1.5, x_le_min_in: 0.5, debounce: 250}
  state_feedback:
    delay_samples: 18
    servo: {a: [1.6958, -0.7189], b: [0.012204, 0.0109]}
    dist_tau_s: 0.003
    slow_tau_s: 1.0
    weights: {q_x: 1.0, q_i: 0.0001, r: 0.01}
    noise: {meas_sigma_in: 0.6088, phi_sigma_u: 0.0107, servo_sigma_u: 0.01, le_sigma_in: 0.005, slow_sigma_u: 1.0}
    observer_pole: 0.8
    schedule_tau_s: 0.1
    schedule:
      - p0_psia: 14.8
        static_map: [-26.277118245962473, 8.569553978962052, -0.484665923809151, 0.006105485620727794]
        phi_min_deg: 11.400036433133863
        phi_max_deg: 19.290910531271766
        le_x_in: [4.0, 10.0, 16.0]
        le_tau_s: [0.05887, 0.05589, 0.05277]
        dist_sigma_u: 2.6987
      - p0_psia: 18.81
        static_map: [-37.64412986331115, 10.49897300469786, -0.5758828027791241, 0.007536239632777609]
        phi_min_deg: 12.056746552764958
        phi_max_deg: 19.92990807373223
        le_x_in: [4.0, 10.0, 16.0]
        le_tau_s: [0.06161, 0.05852, 0.05495]
        dist_sigma_u: 2.8595
      - p0_psia: 22.85
        static_map: [-42.05306198050065, 11.033441619815653, -0.5832776488368833, 0.007305342404543023]
        phi_min_deg: 12.462502097360407
        phi_max_deg: 20.345317994682183
        le_x_in: [4.0, 10.0, 16.0]
        le_tau_s: [0.06396, 0.06076, 0.05696]
        dist_sigma_u: 3.0005
# identification record:
#   re4.5 x 4.0: {"phi_deg": 18.8292943965307, "tau_s": 0.05887349796433513, "fit_rms_in": 0.005543743972204875, "gain_in_per_deg": -3.20257955631072}
#   re4.5 x 10.0: {"phi_deg": 16.742158197573225, "tau_s": 0.05588645461024085, "fit_rms_in": 0.0025735709159154753, "gain_in_per_deg": -2.526210187427459}
#   re4.5 x 16.0: {"phi_deg": 13.585808558318062, "tau_s": 0.05276823061552286, "fit_rms_in": 0.0016801394301052131, "gain_in_per_deg": -1.2321955865533245}
#   re4.5 noise at 15.35 deg: {"meas_sigma_in": 0.6201373947452868, "meas_rms_in": 0.3414741338637165, "x_rms_in": 0.6209508728556592, "x_mean_in": 13.12737667207212, "dist_sigma_u": 2.698658093608208, "phi_sigma_u": 0.010052307795467346}
#   re5.8 x 4.0: {"phi_deg": 19.49688419007903, "tau_s": 0.06161293404153703, "fit_rms_in": 0.005471170386061137, "gain_in_per_deg": -3.3968127011176668}
#   re5.8 x 10.0: {"phi_deg": 17.54040355211866, "tau_s": 0.05851862190731229, "fit_rms_in": 0.002530403523579084, "gain_in_per_deg": -2.7386379746805414}
#   re5.8 x 16.0: {"phi_deg": 14.82022624662447, "tau_s": 0.05494941457339221, "fit_rms_in": 0.0014266065513651729, "gain_in_per_deg": -1.6141999682932318}
#   re5.8 noise at 15.99 deg: {"meas_sigma_in": 0.5968447634796669, "meas_rms_in": 0.33996777721180643, "x_rms_in": 0.6466724512636869, "x_mean_in": 13.743588562712214, "dist_sigma_u": 2.859544842040916, "phi_sigma_u": 0.010793711602759663}
#   re7.0 x 4.0: {"phi_deg": 19.92752875212413, "tau_s": 0.0639639417192754, "fit_rms_in": 0.005502636844888254, "gain_in_per_deg": -3.5358846461854334}
#   re7.0 x 10.0: {"phi_deg": 18.05930138445887, "tau_s": 0.06076477766766356, "fit_rms_in": 0.00247470093616415, "gain_in_per_deg": -2.8836922344360585}
#   re7.0 x 16.0: {"phi_deg": 15.521034665521256, "tau_s": 0.05695545334949339, "fit_rms_in": 0.0014190467718753297, "gain_in_per_deg": -1.8120396908527614}
#   re7.0 noise at 16.40 deg: {"meas_sigma_in": 0.6094757114523834, "meas_rms_in": 0.3400296514704044, "x_rms_in": 0.6683586423561075, "x_mean_in": 14.190892105833443, "dist_sigma_u": 3.0004672419660854, "phi_sigma_u": 0.011131246194009084}
