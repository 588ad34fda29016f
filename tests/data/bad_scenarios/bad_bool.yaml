# expect: set_boundary_glitch: expected true or false, got .maybe.
name: bad
duration_s: 2
set_boundary_glitch: maybe
