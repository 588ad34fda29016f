# expect: measurement.method: .rise_60. is not one of rise_25
name: bad
duration_s: 2
measurement: {method: rise_60}
