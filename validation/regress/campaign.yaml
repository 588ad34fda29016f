# The regression campaign of `make test`: short closed-loop runs whose metrics (e_RMS, overshoot,
# settling, steady error, unstarts, overruns) are compared with baseline.json.
#   build/default/app/stc regress validation/regress/campaign.yaml --baseline validation/regress/baseline.json
# After an intended change, rewrite the baseline with --update and commit it with the change.
name: regress
runs:
  - integral_step.yaml
  - stack_step.yaml
  - integral_hole.yaml
  - reduced_hole.yaml
  - lqg_step.yaml        # the controllers beyond the rig (docs/results/beyond-the-rig.md)
  - lqr_step.yaml
  - lqg_hole.yaml
  - lqg_governed_hold.yaml  # the constraint layer holding its safe point
