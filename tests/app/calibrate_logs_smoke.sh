#!/bin/bash
# `stc calibrate --logs` end to end on a short log without truth: it says what the log informs, fits one
# parameter, writes a calibration that a scenario accepts, and refuses a log of another layout (exit 2, naming
# what is missing and the version that wrote it). The round trip's accuracy is validation.calibrate_logs.
set -euo pipefail
stc="$1"; src="$2"
w=$(mktemp -d); trap 'rm -rf "$w"' EXIT
cat > "$w/run.yaml" <<YAML
name: smoke
seed: 5
duration_s: 3.5
sample_rate_hz: 1000
operating_point: {p0_psia: 23.6, t0_R: 520}
run_sequence: {tare_s: 1.0, tare_deg: 0}
ramp_program: {type: steps, steps: [[0, 17]]}
output: {truth: false}
YAML
"$stc" run "$w/run.yaml" -o "$w/run.h5" --no-progress > /dev/null
"$stc" calibrate --logs "$w/run.h5" --params friction.cf_ref --max-evals 8 -o "$w/cal.yaml" --work "$w/work" --json \
  > "$w/out.json" 2> "$w/err.txt"
grep -q "run.h5: informs static, tare, unsteady" "$w/err.txt" || { cat "$w/err.txt"; echo "no 'informs' line"; exit 1; }
/usr/bin/python3 - "$w" "$src" <<'PY'
import json, sys, yaml
w = sys.argv[1]
out = json.load(open(f"{w}/out.json"))
cal = yaml.safe_load(open(f"{w}/cal.yaml"))
cf = out["fitted"]["friction.cf_ref"]["value"]
assert 0.0015 <= cf <= 0.0035, cf
assert abs(cal["friction"]["cf_ref"] - cf) < 1e-8, (cal["friction"]["cf_ref"], cf)
assert cal["log_fit"]["fitted"][0]["key"] == "friction.cf_ref", cal["log_fit"]
# one log made with the shipped calibration: the fit stays within its 10 % of the shipped value
shipped = yaml.safe_load(open(sys.argv[2] + "/data/plant_calibration.yaml"))["friction"]["cf_ref"]
assert abs(cf / shipped - 1) < 0.10, (cf, shipped)
PY
printf 'name: uses\nduration_s: 1\nplant: {calibration: %s}\n' "$w/cal.yaml" > "$w/uses.yaml"
"$stc" run "$w/uses.yaml" --check > /dev/null
/usr/bin/python3 -c "
import h5py, numpy as np, sys
with h5py.File(sys.argv[1], 'w') as f:
    f.attrs['stc_version'] = '0.0.9'; f.attrs['git_revision'] = 'abc123'; f.attrs['ramp_program'] = '0:17'
    f['time_s'] = np.arange(10) * 1e-3; f['readings/volts'] = np.zeros((10, 17))
" "$w/old.h5"
set +e
"$stc" calibrate --logs "$w/old.h5" -o "$w/never.yaml" --work "$w/work" 2> "$w/old.txt"
rc=$?
set -e
[ "$rc" = 2 ] || { echo "old log: exit $rc, expected 2"; cat "$w/old.txt"; exit 1; }
grep -q "old.h5: written by stc 0.0.9 (revision abc123) (the plant-run layout" "$w/old.txt" || { cat "$w/old.txt"; exit 1; }
grep -q "lacks sample/p_psia" "$w/old.txt" || { cat "$w/old.txt"; exit 1; }
[ ! -e "$w/never.yaml" ] || { echo "wrote a calibration from a refused log"; exit 1; }
echo "calibrate --logs smoke: ok ($(grep -o "cf_ref [0-9.e-]*" "$w/err.txt" | tail -1))"
