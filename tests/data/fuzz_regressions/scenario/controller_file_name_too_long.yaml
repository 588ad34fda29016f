# A controller.file named past the system's limit: the scenario reader's existence check threw filesystem_error.
name: x
duration_s: 1
ramp_program: {type: steps, steps: [[0, 17]]}
controller: {mode: stack, file: cccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccc.yaml}
