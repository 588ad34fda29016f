# expect: controller.file: '.*nowhere.yaml' does not exist; expected a CONTROLLER.yaml
name: bad
duration_s: 2
x_des:
  steps: [[0, 12]]
controller: {mode: stack, file: nowhere.yaml}
