# Robustness campaign for variant lqg with the constraint layer (beyond_lqg_governed.yaml): 200 runs over
# Re 4.5-7.6e6/ft, the controller's static gain and tau_LE +-20 % and its delay +-5 samples against the plant, and
# the noise seeds (splitmix64 of the campaign seed and the run index; the same draws in the five campaigns).
# The rig variant has no tau or delay in its command path: only its gain error acts.
#   build/default/app/stc sweep validation/beyond/campaign_lqg-gov.yaml -o build/default/beyond/campaign_lqg-gov.h5 -j 2
name: beyond-lqg-gov
base: campaign_base.yaml
seed: 1111
overrides:
  controller.file: ../../scenarios/library/controllers/beyond_lqg_governed.yaml
monte_carlo:
  runs: 200
  dispersions:
    operating_point.re_per_ft: {uniform: [4.5e6, 7.6e6]}
    controller.model_error.gain_scale: {uniform: [0.8, 1.2]}
    controller.model_error.tau_scale: {uniform: [0.8, 1.2]}
    controller.model_error.delay_offset_samples: {integer: [-5, 5]}
