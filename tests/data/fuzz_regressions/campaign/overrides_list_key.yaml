# An override whose key is a list: yaml-cpp's bad conversion escaped.
name: x
base: closed_loop_base.yaml
overrides: {[1, 2]: 3}
grid:
  seed: [1]
