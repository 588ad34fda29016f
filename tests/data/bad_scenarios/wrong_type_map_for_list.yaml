# expect: ramp_program.steps: expected a non-empty list of \[t_s, value\] pairs, got a map
name: bad
duration_s: 2
ramp_program:
  type: steps
  steps: {t: 0, deg: 17}
