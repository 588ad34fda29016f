# expect: ramp_program.steps\[1\]: 40 is out of range; expected an angle in the actuator.s range 0 to 25 deg
name: bad
duration_s: 2
ramp_program:
  type: steps
  steps: [[0, 17], [1, 40]]
