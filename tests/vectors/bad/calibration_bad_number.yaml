grid:
  cells: 200
ramp:
  cd: abc
