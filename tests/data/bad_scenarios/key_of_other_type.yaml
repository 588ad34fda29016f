# expect: ramp_program.hold_s: not a key of type steps
name: bad
duration_s: 2
ramp_program:
  type: steps
  steps: [[0, 17]]
  hold_s: 0.1
