# expect: ramp_program.steps\[2\]: times must increase; 0.5 follows 1
name: bad
duration_s: 2
ramp_program:
  type: steps
  steps: [[0, 17], [1, 19], [0.5, 18]]
