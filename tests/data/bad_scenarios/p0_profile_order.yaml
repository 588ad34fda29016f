# expect: disturbances.p0_profile\[1\]: times must increase; 2 follows 3
name: bad
duration_s: 5
disturbances:
  p0_profile: [[3, 20], [2, 19]]
