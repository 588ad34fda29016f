#!/usr/bin/env bash
# Every malformed scenario in tests/data/bad_scenarios/ fails with exit 2, one line on stderr naming the file,
# line and column and the key path with what was expected (the file's first line: "# expect: REGEX"), and
# nothing is written (neither -o nor the scenario's default log).
set -uo pipefail
stc=$1; dir=$2; tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
fail=0; n=0
for f in "$dir"/*.yaml; do
  n=$((n + 1))
  expect=$(head -1 "$f" | sed -n 's/^# expect: //p')
  (cd "$tmp" && "$stc" run "$f" -o "$tmp/out.h5" > "$tmp/out" 2> "$tmp/err"); rc=$?
  err=$(cat "$tmp/err")
  if [ "$rc" -ne 2 ]; then echo "FAIL $f: exit $rc, expected 2 ($err)"; fail=1; continue; fi
  if [ "$(wc -l < "$tmp/err")" -ne 1 ]; then echo "FAIL $f: stderr is not one line: $err"; fail=1; fi
  if ! grep -Eq "^stc run: $f:[0-9]+:[0-9]+: " "$tmp/err"; then echo "FAIL $f: no file:line:column in: $err"; fail=1; fi
  if ! grep -Eq -- "$expect" "$tmp/err"; then echo "FAIL $f: '$expect' not in: $err"; fail=1; fi
  if [ -s "$tmp/out" ]; then echo "FAIL $f: stdout not empty"; fail=1; fi
  if [ -e "$tmp/out.h5" ] || [ -e "$tmp/runs" ]; then echo "FAIL $f: something was written"; fail=1; fi
done
[ "$n" -ge 15 ] || { echo "FAIL: only $n bad scenarios"; fail=1; }
[ $fail -eq 0 ] && echo "ok: $n bad scenarios refused"
exit $fail
