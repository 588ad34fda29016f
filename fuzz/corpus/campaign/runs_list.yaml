# A runs: list (as validation/regress/campaign.yaml), its paths from scenarios/campaigns/, with a label,
# overrides and a tolerance.
name: regress-seed
runs:
  - ../../validation/regress/integral_step.yaml
  - {file: ../library/6.12.yaml, label: 6.12-lqg, overrides: {controller.file: controllers/beyond_lqg.yaml}}
tolerances:
  e_rms_meas_vs_des_in: {abs: 0.01, rel: 0.05}
