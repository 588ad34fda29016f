# expect: seed: duplicate key
name: bad
seed: 1
duration_s: 2
seed: 2
