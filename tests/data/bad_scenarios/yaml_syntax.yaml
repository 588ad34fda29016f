# expect: end of sequence flow not found|illegal|flow
name: bad
duration_s: 2
ramp_program:
  type: steps
  steps: [[0, 17], [1, 19]
