#!/usr/bin/env bash
# SIGINT in the middle of a run: the log is readable while it is being written (SWMR), stc exits within
# 100 ms of the signal with 130, the log then holds every sample up to the stop (contiguous, no gap) and
# records the ramp commanded to its safe angle (0 deg). The budget is STC_SIGINT_BUDGET_MS (default 100): the
# sanitizer build's test preset gives more, since LeakSanitizer scans the heap at exit (≈ 40 ms measured) and
# ASan slows the stop path itself about twice.
set -uo pipefail
budget_ms=${STC_SIGINT_BUDGET_MS:-100}
stc=$1; scenario=$2
py=/usr/bin/python3; [ -x "$py" ] || py=python3
tmp=$(mktemp -d); trap 'kill $pid 2>/dev/null; rm -rf "$tmp"' EXIT
"$stc" run "$scenario" -o "$tmp/run.h5" --no-progress > "$tmp/out" 2> "$tmp/err" &
pid=$!
# Wait until a reader sees at least 1000 rows of the log being written.
seen=0
for i in $(seq 1 200); do
  seen=$("$py" - "$tmp/run.h5" <<'PY' 2>/dev/null || echo 0
import sys, h5py
with h5py.File(sys.argv[1], "r", libver="latest", swmr=True) as f:
    print(f["time_s"].shape[0])
PY
)
  [ "${seen:-0}" -ge 1000 ] && break
  sleep 0.05
done
[ "${seen:-0}" -ge 1000 ] || { echo "FAIL: the log was not readable while written (rows seen: $seen)"; cat "$tmp/err"; exit 1; }
t0=$(date +%s%N)
kill -INT $pid
wait $pid; rc=$?
t1=$(date +%s%N)
ms=$(( (t1 - t0) / 1000000 ))
echo "rows seen while running: $seen; exit $rc after $ms ms"
[ $rc -eq 130 ] || { echo "FAIL: exit $rc, expected 130"; cat "$tmp/err"; exit 1; }
[ $ms -le "$budget_ms" ] || { echo "FAIL: $ms ms from SIGINT to exit, expected <= $budget_ms"; exit 1; }
grep -q "stopped (signal SIGINT)" "$tmp/err" || { echo "FAIL: no stop message"; cat "$tmp/err"; exit 1; }
"$py" - "$tmp/run.h5" "$seen" <<'PY'
import sys, h5py, numpy as np
f = h5py.File(sys.argv[1], "r")
n = int(f.attrs["samples"])
t = f["time_s"][:]
k = np.arange(1, len(t) + 1) * 1e-3
assert len(t) == n, (len(t), n)
assert n >= int(sys.argv[2]), "fewer rows than were seen while running"
assert np.allclose(t, k, rtol=0, atol=1e-9), "the samples are not contiguous"
for name in ("readings/volts", "actuator/phi_cmd_deg", "truth/x_le_in", "control/x_meas_in"):
    assert f[name].shape[0] == n, name
assert f.attrs["stop_reason"] in (b"signal", "signal"), f.attrs["stop_reason"]
assert float(f.attrs["final_command_deg"]) == 0.0, "the ramp was not commanded to its safe angle"
assert float(f.attrs["stop_signal"]) == 2
print(f"ok: {n} samples logged up to the signal, final command 0 deg")
PY
