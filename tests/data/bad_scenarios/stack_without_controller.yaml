# expect: controller: mode stack needs exactly one of file \(a CONTROLLER.yaml\) or stack
name: bad
duration_s: 2
x_des:
  steps: [[0, 12]]
controller: {mode: stack}
