# expect: plant.solvr: unknown key; expected one of solver,
name: bad
duration_s: 2
plant:
  solvr: fitted
