# expect: seed: expected an integer, got .1.5.
name: bad
duration_s: 2
seed: 1.5
