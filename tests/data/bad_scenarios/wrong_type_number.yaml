# expect: duration_s: expected a finite number, got .fast.
name: bad
duration_s: fast
