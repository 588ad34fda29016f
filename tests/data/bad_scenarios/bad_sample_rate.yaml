# expect: sample_rate_hz: 5000 is out of range; expected 1000 or 10000
name: bad
duration_s: 2
sample_rate_hz: 5000
