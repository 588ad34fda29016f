# expect: plant.solver: .magic. is not one of fitted, captured
name: bad
duration_s: 2
plant: {solver: magic}
