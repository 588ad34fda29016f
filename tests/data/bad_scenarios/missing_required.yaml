# expect: duration_s: missing; expected a number, 0 < duration_s <= 600
name: bad
seed: 3
