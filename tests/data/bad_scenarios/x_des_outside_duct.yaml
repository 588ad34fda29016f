# expect: x_des.schedule_in\[1\]: 30 is out of range; expected a position in the duct, 0 <= x <= 24 in
name: bad
duration_s: 2
x_des:
  schedule_in: [12, 30]
