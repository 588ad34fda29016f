name: bad-override
base: short_base.yaml
grid:
  controller.ki_deg_per_in_s: [1.0, 500]
