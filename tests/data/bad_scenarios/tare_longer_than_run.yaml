# expect: run_sequence.tare_s: the sequence \(3 s\) is not shorter than duration_s
name: bad
duration_s: 2
run_sequence: {tare_s: 3}
