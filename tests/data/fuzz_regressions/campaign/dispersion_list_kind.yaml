# A distribution named by a list instead of uniform/normal/integer/choice: yaml-cpp's bad conversion escaped.
name: x
base: closed_loop_base.yaml
monte_carlo:
  runs: 2
  dispersions:
    operating_point.p0_psia: {[1]: [22.0, 25.0]}
