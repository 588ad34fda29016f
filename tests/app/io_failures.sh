#!/bin/sh
# io_failures.sh STC: what the disk does to a run. A run killed with SIGKILL leaves a log that every reader opens,
# says it was not closed cleanly and holds the samples up to the last flush; a full disk (a file-size limit, so no
# root is needed) ends `stc run`, `stc plant run`, `stc replay`, `stc export` and `stc sweep` with exit 1 and one
# line naming the file, never a crash, and leaves no truncated CSV; an unwritable output fails before anything runs.
stc="$1"
root=$(cd "$(dirname "$0")/../.." && pwd)
dir=$(mktemp -d) || exit 2
trap 'rm -rf "$dir"' EXIT
fails=0
fail() { echo "FAIL: $*" >&2; fails=$((fails + 1)); }
# expect RC PATTERN CMD...: the exit code, and stderr's last line matching PATTERN.
expect() {
  want=$1 pat=$2
  shift 2
  "$@" > "$dir/out" 2> "$dir/err"
  rc=$?
  [ "$rc" -eq "$want" ] || fail "$* ended with $rc, expected $want: $(tail -n 2 "$dir/err")"
  tail -n 1 "$dir/err" | grep -q -- "$pat" || fail "$*: stderr does not say '$pat': $(tail -n 1 "$dir/err")"
}
# limited CMD...: CMD with files limited to 200 KiB (writes beyond fail with EFBIG, as on a full disk).
limited() { (trap '' XFSZ; ulimit -f 200; exec "$@"); }

# --- SIGKILL: a run paced by the clock, killed after about 2.5 s.
cat > "$dir/rt.yaml" << 'YAML'
name: rt-kill
duration_s: 30
loop: {clock: realtime}
YAML
"$stc" run "$dir/rt.yaml" -o "$dir/killed.h5" --no-progress > /dev/null 2>&1 &
pid=$!
sleep 3
kill -9 $pid
wait $pid 2> /dev/null
"$stc" summary "$dir/killed.h5" --json > "$dir/sum.json" 2> "$dir/sum.err" || fail "summary of the killed log ended with $?"
grep -q '"closed_cleanly": false' "$dir/sum.json" || fail "summary does not say the killed log was not closed cleanly"
grep -q "not closed cleanly" "$dir/sum.err" || fail "summary does not warn about the killed log"
samples=$(sed -n 's/.*"samples": \([0-9]*\).*/\1/p' "$dir/sum.json")
[ "${samples:-0}" -ge 1000 ] || fail "the killed log holds ${samples:-no} samples, expected at least 1 s of them"
"$stc" export "$dir/killed.h5" --csv "$dir/killed_csv" > /dev/null 2>&1 || fail "export of the killed log failed"
rows=$(($(wc -l < "$dir/killed_csv/samples.csv") - 1))
[ "$rows" -eq "${samples:-0}" ] || fail "export wrote $rows rows of the killed log, summary counted $samples"
if /usr/bin/python3 -c "import h5py" 2> /dev/null; then
  n=$(/usr/bin/python3 -c "import h5py,sys; f=h5py.File(sys.argv[1],'r',libver='latest',swmr=True); print(f['time_s'].shape[0])" "$dir/killed.h5")
  [ "$n" -ge "${samples:-0}" ] || fail "h5py reads $n rows of the killed log"
fi

# --- a full disk.
"$stc" run "$root/scenarios/library/default.yaml" -o "$dir/good.h5" --no-progress > /dev/null || fail "the default run failed"
expect 1 "run log '$dir/full_run.h5': cannot" limited "$stc" run "$root/scenarios/library/default.yaml" -o "$dir/full_run.h5" --no-progress
expect 1 "run log '$dir/full_plant.h5': cannot" limited "$stc" plant run --ramp-program 0:0,0.3:17.5 --duration 4 -o "$dir/full_plant.h5"
expect 1 "run log '$dir/full_replay.h5': cannot" limited "$stc" replay "$dir/good.h5" -o "$dir/full_replay.h5"
expect 1 "cannot write '$dir/full_csv/samples.csv'" limited "$stc" export "$dir/good.h5" --csv "$dir/full_csv"
ls "$dir/full_csv" | grep -q . && fail "export to a full disk left files: $(ls "$dir/full_csv")"
"$stc" summary "$dir/full_run.h5" > /dev/null 2>&1 || fail "the log of a run that hit a full disk does not read"

# --- an output that cannot be written: refused before anything runs.
expect 1 "cannot create the HDF5 file '/proc/stc_results.h5.partial'" \
  "$stc" sweep "$root/tests/app/data/small_mc.yaml" -o /proc/stc_results.h5 -j 1
expect 1 "run log '/proc/stc_run.h5': cannot create" "$stc" run "$root/scenarios/library/default.yaml" -o /proc/stc_run.h5 --no-progress

[ $fails -eq 0 ] || exit 1
echo "killed log: $samples samples read back; full disk: run, plant run, replay, export exit 1; unwritable: sweep, run exit 1"
