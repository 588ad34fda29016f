# expect: controller.stack.kii: unknown key
name: bad
duration_s: 2
x_des:
  steps: [[0, 12]]
controller:
  mode: stack
  stack: {kii: 0.0075}
