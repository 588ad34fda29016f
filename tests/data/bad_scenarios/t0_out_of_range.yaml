# expect: operating_point.t0_R: 700 is out of range; expected 400 <= t0_R <= 600
name: bad
duration_s: 2
operating_point: {p0_psia: 23, t0_R: 700}
