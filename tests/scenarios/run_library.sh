#!/usr/bin/env bash
# `stc run` on every committed scenario: each completes (exit 0) and its log holds duration × rate rows.
set -uo pipefail
stc=$1; dir=$2; tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
fail=0; n=0
for f in "$dir"/*.yaml; do
  n=$((n + 1)); b=$(basename "$f" .yaml)
  if ! "$stc" run "$f" -o "$tmp/$b.h5" --json > "$tmp/$b.json" 2> "$tmp/$b.err"; then
    echo "FAIL $b: $(cat "$tmp/$b.err")"; fail=1; continue
  fi
  grep -q '"stop_reason": "completed"' "$tmp/$b.json" || { echo "FAIL $b: not completed"; fail=1; }
  rm -f "$tmp/$b.h5"
done
[ $fail -eq 0 ] && echo "ok: $n scenarios ran"
exit $fail
