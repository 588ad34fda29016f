# expect: operating_point.re_per_ft: give p0_psia or re_per_ft, not both
name: bad
duration_s: 2
operating_point:
  p0_psia: 23
  re_per_ft: 7.0e6
