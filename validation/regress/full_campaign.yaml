# The full regression campaign of `make validate`: every Ch VI run of the library, their metrics
# compared with full_baseline.json. After an intended change: --update, and commit the baseline with it.
#   build/default/app/stc regress validation/regress/full_campaign.yaml --baseline validation/regress/full_baseline.json
name: regress-full
runs:
  - ../../scenarios/library/6.1.yaml
  - ../../scenarios/library/6.2.yaml
  - ../../scenarios/library/6.3.yaml
  - ../../scenarios/library/6.4.yaml
  - ../../scenarios/library/6.5.yaml
  - ../../scenarios/library/6.6.yaml
  - ../../scenarios/library/6.7.yaml
  - ../../scenarios/library/6.8.yaml
  - ../../scenarios/library/6.9.yaml
  - ../../scenarios/library/6.10.yaml
  - ../../scenarios/library/6.11.yaml
  - ../../scenarios/library/6.12.yaml
  - ../../scenarios/library/6.13.yaml
  - ../../scenarios/library/6.14.yaml
  - ../../scenarios/library/6.15.yaml
  - ../../scenarios/library/6.16.yaml
  - ../../scenarios/library/6.17.yaml
  - ../../scenarios/library/6.18.yaml
  - ../../scenarios/library/6.19.yaml
  - ../../scenarios/library/6.20.yaml
  - ../../scenarios/library/6.21.yaml
  - ../../scenarios/library/6.22.yaml
  - ../../scenarios/library/6.23.yaml
  - ../../scenarios/library/6.24.yaml
  - ../../scenarios/library/fig6.17-on.yaml
  - ../../scenarios/library/fig6.17-off.yaml
  - ../../scenarios/library/unstart-protect.yaml
# The controllers beyond the rig on the runs that compare them with the rig loop (docs/results/beyond-the-rig.md).
  - {file: ../../scenarios/library/6.2.yaml, label: 6.2-lqg, overrides: {controller.file: controllers/beyond_lqg.yaml}}
  - {file: ../../scenarios/library/6.10.yaml, label: 6.10-lqg, overrides: {controller.file: controllers/beyond_lqg.yaml}}
  - {file: ../../scenarios/library/6.11.yaml, label: 6.11-lqg, overrides: {controller.file: controllers/beyond_lqg.yaml}}
  - {file: ../../scenarios/library/6.12.yaml, label: 6.12-lqg, overrides: {controller.file: controllers/beyond_lqg.yaml}}
  - {file: ../../scenarios/library/6.17.yaml, label: 6.17-lqg, overrides: {controller.file: controllers/beyond_lqg.yaml}}
  - {file: ../../scenarios/library/6.19.yaml, label: 6.19-lqg, overrides: {controller.file: controllers/beyond_lqg.yaml}}
  - {file: ../../scenarios/library/6.21.yaml, label: 6.21-lqg, overrides: {controller.file: controllers/beyond_lqg.yaml}}
  - {file: ../../scenarios/library/6.23.yaml, label: 6.23-lqg, overrides: {controller.file: controllers/beyond_lqg.yaml}}
  - {file: ../../scenarios/library/fig6.17-on.yaml, label: fig6.17-on-lqg, overrides: {controller.file: controllers/beyond_lqg.yaml}}
  - {file: ../../scenarios/library/6.2.yaml, label: 6.2-lqr, overrides: {controller.file: controllers/beyond_lqr.yaml}}
  - {file: ../../scenarios/library/6.10.yaml, label: 6.10-lqr, overrides: {controller.file: controllers/beyond_lqr.yaml}}
  - {file: ../../scenarios/library/6.11.yaml, label: 6.11-lqr, overrides: {controller.file: controllers/beyond_lqr.yaml}}
  - {file: ../../scenarios/library/6.12.yaml, label: 6.12-lqr, overrides: {controller.file: controllers/beyond_lqr.yaml}}
  - {file: ../../scenarios/library/6.17.yaml, label: 6.17-lqr, overrides: {controller.file: controllers/beyond_lqr.yaml}}
  - {file: ../../scenarios/library/6.19.yaml, label: 6.19-lqr, overrides: {controller.file: controllers/beyond_lqr.yaml}}
  - {file: ../../scenarios/library/6.21.yaml, label: 6.21-lqr, overrides: {controller.file: controllers/beyond_lqr.yaml}}
  - {file: ../../scenarios/library/6.23.yaml, label: 6.23-lqr, overrides: {controller.file: controllers/beyond_lqr.yaml}}
  - {file: ../../scenarios/library/fig6.17-on.yaml, label: fig6.17-on-lqr, overrides: {controller.file: controllers/beyond_lqr.yaml}}
# The lqg with its constraint layer, and measuring with the template method, on the schedule, the step and the P0
# decrease.
  - {file: ../../scenarios/library/6.2.yaml, label: 6.2-lqg-gov, overrides: {controller.file: controllers/beyond_lqg_governed.yaml}}
  - {file: ../../scenarios/library/6.10.yaml, label: 6.10-lqg-gov, overrides: {controller.file: controllers/beyond_lqg_governed.yaml}}
  - {file: ../../scenarios/library/6.11.yaml, label: 6.11-lqg-gov, overrides: {controller.file: controllers/beyond_lqg_governed.yaml}}
  - {file: ../../scenarios/library/6.12.yaml, label: 6.12-lqg-gov, overrides: {controller.file: controllers/beyond_lqg_governed.yaml}}
  - {file: ../../scenarios/library/fig6.17-on.yaml, label: fig6.17-on-lqg-gov, overrides: {controller.file: controllers/beyond_lqg_governed.yaml}}
  - {file: ../../scenarios/library/6.2.yaml, label: 6.2-lqg-tpl, overrides: {controller.file: controllers/beyond_lqg_template.yaml, measurement.template: ../../data/le_template_1khz.yaml}}
  - {file: ../../scenarios/library/6.10.yaml, label: 6.10-lqg-tpl, overrides: {controller.file: controllers/beyond_lqg_template.yaml, measurement.template: ../../data/le_template_1khz.yaml}}
  - {file: ../../scenarios/library/6.11.yaml, label: 6.11-lqg-tpl, overrides: {controller.file: controllers/beyond_lqg_template.yaml, measurement.template: ../../data/le_template_1khz.yaml}}
  - {file: ../../scenarios/library/6.12.yaml, label: 6.12-lqg-tpl, overrides: {controller.file: controllers/beyond_lqg_template.yaml, measurement.template: ../../data/le_template_1khz.yaml}}
  - {file: ../../scenarios/library/fig6.17-on.yaml, label: fig6.17-on-lqg-tpl, overrides: {controller.file: controllers/beyond_lqg_template.yaml, measurement.template: ../../data/le_template_1khz.yaml}}
