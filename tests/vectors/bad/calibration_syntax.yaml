ramp: [1, 2
