# A tolerance whose metric name is a list: yaml-cpp's bad conversion escaped.
name: x
base: closed_loop_base.yaml
tolerances: {[x]: {abs: 1}}
grid:
  seed: [1]
