# expect: x_des: missing; the integral controller needs an x_des schedule
name: bad
duration_s: 2
controller: {mode: integral}
