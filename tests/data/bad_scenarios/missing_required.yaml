# expect: duration_s: missing; expected the run.s duration in s
name: bad
seed: 3
