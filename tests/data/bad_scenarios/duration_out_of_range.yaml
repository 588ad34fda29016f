# expect: duration_s: -1 is out of range; expected 0 < duration_s <= 600
name: bad
duration_s: -1
