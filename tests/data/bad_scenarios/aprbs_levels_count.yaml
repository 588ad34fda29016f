# expect: ramp_program.levels_deg: expected 5 levels \(one per symbol 0-4\), got 4
name: bad
duration_s: 2
ramp_program:
  type: aprbs
  levels_deg: [16, 17, 18, 19]
