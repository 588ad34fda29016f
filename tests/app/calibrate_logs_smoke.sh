#!/bin/bash
# `stc calibrate --logs` end to end on a short log without truth: it says what the log informs, fits one
# parameter, writes a calibration that a scenario accepts, names a dead channel and fits without it, refuses a log
# with nothing to fit and a log of another layout (exit 2, naming what is missing, and for the layout the version that
# wrote it; nothing written). The round trip's accuracy is validation.calibrate_logs.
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
grep -q "run.h5: informs downstream, static, tare, unsteady" "$w/err.txt" || { cat "$w/err.txt"; echo "no 'informs' line"; exit 1; }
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
# A dead channel: station 5 stuck at one reading. Named as excluded, the fit goes on without it.
/usr/bin/python3 -c "
import h5py, shutil, sys
shutil.copy(sys.argv[1], sys.argv[2])
with h5py.File(sys.argv[2], 'r+') as f:
    p = f['sample/p_psia']; col = p[:, 4]; col[:] = col[0]; p[:, 4] = col
" "$w/run.h5" "$w/dead.h5"
"$stc" calibrate --logs "$w/dead.h5" --params friction.cf_ref --max-evals 4 -o "$w/dead.yaml" --work "$w/work" \
  > /dev/null 2> "$w/dead.txt"
grep -q "dead.h5: station(s) 5 excluded" "$w/dead.txt" || { cat "$w/dead.txt"; echo "dead station not named"; exit 1; }
grep -q "^  cf_ref: " "$w/dead.yaml" || { echo "no calibration from the log with a dead channel"; exit 1; }
# A log with an optical LE track (a shadowgraph's 500 frames/s, as a rig user adds it; here the plant's LE at the
# frames, its truth then removed): its statistics join the fit, and the replay at the same calibration matches them.
sed 's/output: {truth: false}/output: {truth: true}/' "$w/run.yaml" > "$w/opt.yaml"
"$stc" run "$w/opt.yaml" -o "$w/opt.h5" --no-progress > /dev/null
/usr/bin/python3 -c "
import h5py, numpy as np, sys
with h5py.File(sys.argv[1], 'r+') as f:
    t, x, formed = f['time_s'][:], f['truth/x_le_in'][:], f['truth/formed'][:]
    k = np.arange(1, len(t), 2)
    f['optical/time_s'] = t[k]; f['optical/x_le_in'] = np.where(formed[k] > 0, x[k], np.nan)
    del f['truth']; del f['actuator/phi_deg']
" "$w/opt.h5"
"$stc" calibrate --logs "$w/opt.h5" --params ramp.k2_per_deg2 --max-evals 4 -o "$w/opt-cal.yaml" --work "$w/work" \
  --json > "$w/opt.json" 2> "$w/opt.txt"
grep -q "opt.h5: informs .*its optical LE track: 1750 frames, 2 statistics" "$w/opt.txt" \
  || { cat "$w/opt.txt"; echo "optical track not read"; exit 1; }
/usr/bin/python3 - "$w" <<'PY'
import json, math, sys
rows = {r["statistic"]: r for r in json.load(open(sys.argv[1] + "/opt.json"))["statistics"]}
r = rows["held0.xo_mean"]
# the same plant on another seed: the LE's mean over 2.2 s differs by ~0.2 in (std 0.6 in, ~0.1 s correlation)
assert math.isfinite(r["simulated"]) and abs(r["simulated"] - r["logged"]) < 0.6, r
assert "held0.xo_std" in rows, sorted(rows)
PY
# A log with nothing to fit: no tare, no held command, no programme -> exit 2 naming what it lacks, nothing written.
sed -e 's/tare_s: 1.0/tare_s: 0/' -e 's/duration_s: 3.5/duration_s: 1.2/' \
    -e 's/steps: \[\[0, 17\]\]/steps: [[0, 16], [0.3, 17], [0.6, 16], [0.9, 17]]/' "$w/run.yaml" > "$w/none.yaml"
"$stc" run "$w/none.yaml" -o "$w/none.h5" --no-progress > /dev/null
set +e
"$stc" calibrate --logs "$w/none.h5" -o "$w/never.yaml" --work "$w/work" 2> "$w/none.txt"
rc=$?
set -e
[ "$rc" = 2 ] || { echo "empty log: exit $rc, expected 2"; cat "$w/none.txt"; exit 1; }
grep -q "none.h5: informs nothing .* it has no tare .*, no held command .*, no APRBS programme" "$w/none.txt" \
  || { cat "$w/none.txt"; echo "no 'lacks' line"; exit 1; }
grep -q "the logs inform none of the parameters asked for" "$w/none.txt" || { cat "$w/none.txt"; exit 1; }
[ ! -e "$w/never.yaml" ] || { echo "wrote a calibration from a log with nothing to fit"; exit 1; }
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
