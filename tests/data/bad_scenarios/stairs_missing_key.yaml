# expect: ramp_program.dwell_s: missing; expected a number
name: bad
duration_s: 2
ramp_program: {type: stairs, start_deg: 9, stop_deg: 20, step_deg: 0.5}
