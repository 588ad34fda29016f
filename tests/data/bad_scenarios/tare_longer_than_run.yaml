# expect: run_sequence.tare_s: is not shorter than duration_s
name: bad
duration_s: 2
run_sequence: {tare_s: 3}
