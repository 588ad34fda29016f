# expect: samples_per_set: 0 is out of range; expected 1 <= samples_per_set <= 1000
name: bad
duration_s: 2
samples_per_set: 0
