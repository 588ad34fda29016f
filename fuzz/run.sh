#!/usr/bin/env bash
# Runs the libFuzzer targets of build/fuzz/ (`make fuzz`, `make fuzz-smoke`; docs/fuzzing.md), one at a time:
#   fuzz/run.sh SECONDS [TARGET...]      (targets: scenario controller model le_template campaign run_log; default all)
# Each starts from its committed seeds (fuzz/corpus/TARGET/, read-only) and grows its own corpus in
# $FUZZ_CORPUS/TARGET/ (default build/fuzz/corpus; `make fuzz-smoke` uses a fresh one, so that a smoke run
# costs its seconds and not the replay of a long run's corpus); a finding (a crash, a sanitizer report, an exception other than InputError, an
# input slower than FUZZ_TIMEOUT_S, memory over FUZZ_RSS_MB) is saved under build/fuzz/findings/TARGET/.
# Prints each target's executions per second, coverage and findings; exits 1 when any target found something.
# With FUZZ_FORK=1 a target goes on after a finding (libFuzzer's -fork=1 -ignore_crashes=1), so that one run
# collects every finding instead of stopping at the first.
set -uo pipefail

seconds=${1:?usage: fuzz/run.sh SECONDS [TARGET...]}
shift
targets=("$@")
[ ${#targets[@]} -eq 0 ] && targets=(scenario controller model le_template campaign run_log)
root=$(cd "$(dirname "$0")/.." && pwd)
build=${FUZZ_BUILD:-$root/build/fuzz}
timeout_s=${FUZZ_TIMEOUT_S:-10}
rss_mb=${FUZZ_RSS_MB:-2048}
work=${FUZZ_CORPUS:-$build/corpus}
export LSAN_OPTIONS="suppressions=$root/fuzz/lsan.supp${LSAN_OPTIONS:+:$LSAN_OPTIONS}"

status=0
for t in "${targets[@]}"; do
  bin=$build/fuzz/fuzz_$t
  seeds=$root/fuzz/corpus/$t
  [ -x "$bin" ] || { echo "fuzz: no $bin (build the preset fuzz first: make fuzz)" >&2; exit 2; }
  [ -d "$seeds" ] || { echo "fuzz: no seed corpus $seeds" >&2; exit 2; }
  mkdir -p "$work/$t" "$build/findings/$t"
  args=(-max_total_time="$seconds" -timeout="$timeout_s" -rss_limit_mb="$rss_mb" -print_final_stats=1
        -artifact_prefix="$build/findings/$t/")
  [ -f "$root/fuzz/dict/$t.dict" ] && args+=(-dict="$root/fuzz/dict/$t.dict")
  [ -n "${FUZZ_SEED:-}" ] && args+=(-seed="$FUZZ_SEED")
  [ "${FUZZ_FORK:-0}" = 1 ] && args+=(-fork=1 -ignore_crashes=1 -ignore_timeouts=1 -ignore_ooms=1)
  logf=$build/fuzz-$t.log
  before=$(find "$build/findings/$t" -type f | wc -l)
  "$bin" "${args[@]}" "$work/$t" "$seeds" > "$logf" 2>&1
  rc=$?
  after=$(find "$build/findings/$t" -type f | wc -l)
  # The last status line: "#N DONE cov: C ft: F corp: K/S ... exec/s: E" (fork mode: "#N: cov: ... exec/s E",
  # the last job's rate); the mean rate is N over the seconds.
  stats=$(grep -E '^#[0-9]+' "$logf" | tail -1)
  cov=$(sed -nE 's/.*cov: ([0-9]+).*/\1/p' <<<"$stats")
  ft=$(sed -nE 's/.* ft: ([0-9]+).*/\1/p' <<<"$stats")
  corp=$(sed -nE 's/.* corp: ([0-9]+).*/\1/p' <<<"$stats")
  execs=$(sed -nE 's/^#([0-9]+).*/\1/p' <<<"$stats")
  eps=$(sed -nE 's/.*exec\/s:? ([0-9]+).*/\1/p' <<<"$stats")
  printf 'fuzz %-10s %4ss  execs %-9s exec/s %-6s (last %-6s) cov %-6s ft %-6s corpus %-5s findings %d  (log %s)\n' \
    "$t" "$seconds" "${execs:-?}" $(( ${execs:-0} / seconds )) "${eps:-?}" "${cov:-?}" "${ft:-?}" "${corp:-?}" \
    $((after - before)) "$logf"
  if [ "$rc" -ne 0 ] || [ "$after" -gt "$before" ]; then
    status=1
    grep -E '^(==[0-9]+==ERROR|SUMMARY|fuzz: |.*runtime error:)' "$logf" | sort | uniq -c | head -20
    find "$build/findings/$t" -type f -newer "$bin" | head -20 | sed 's/^/  finding: /'
  fi
done
exit $status
