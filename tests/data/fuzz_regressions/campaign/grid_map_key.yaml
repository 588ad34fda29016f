# A grid key that is a map (YAML allows it): yaml-cpp's bad conversion escaped (exit 1, no file name).
name: x
base: closed_loop_base.yaml
grid:
  {a: 1}: [1, 2]
