# expect: disturbances.hole.diameter_in: -0.2 is out of range; expected 0 < diameter_in <= 1
name: bad
duration_s: 2
disturbances:
  hole: {open_s: 1, diameter_in: -0.2}
