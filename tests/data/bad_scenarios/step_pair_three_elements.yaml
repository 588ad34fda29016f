# expect: ramp_program.steps\[0\]: expected a pair \[t_s, value\], got a list
name: bad
duration_s: 2
ramp_program:
  type: steps
  steps: [[0, 17, 3]]
