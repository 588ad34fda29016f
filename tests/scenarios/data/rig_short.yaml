# stc-rig's smoke test: 0.3 s on the real clock, sets of 20.
name: rig-short
duration_s: 0.3
samples_per_set: 20
ramp_program: {type: steps, steps: [[0, 17]]}
loop: {clock: realtime, watchdog_s: 0.5}
