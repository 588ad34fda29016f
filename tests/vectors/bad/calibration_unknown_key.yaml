grid:
  cells: 200
ramp:
  cdd: 0.9
