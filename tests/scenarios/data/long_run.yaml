# A long open-loop run for the SIGINT test (tests/scenarios/sigint_run.sh): it is stopped long before the end.
name: long-run
duration_s: 120
run_sequence: {tare_s: 0.5}
ramp_program:
  type: aprbs
measurement: {method: rise_50}
