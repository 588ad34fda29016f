# expect: controller.file: no such file '.*nowhere.yaml'; expected a CONTROLLER.yaml
name: bad
duration_s: 2
x_des:
  steps: [[0, 12]]
controller: {mode: stack, file: nowhere.yaml}
