#!/usr/bin/env bash
# The same scenario and seed give a bit-identical log; replaying it reproduces every command bit for bit;
# another seed gives another log.
set -euo pipefail
stc=$1; scenario=$2
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
"$stc" run "$scenario" -o "$tmp/a.h5" > /dev/null
"$stc" run "$scenario" -o "$tmp/b.h5" > /dev/null
cmp "$tmp/a.h5" "$tmp/b.h5" || { echo "FAIL: same scenario and seed, different logs"; exit 1; }
sed 's/^seed: .*/seed: 8/' "$scenario" > "$tmp/other.yaml"
"$stc" run "$tmp/other.yaml" -o "$tmp/c.h5" > /dev/null
if cmp -s "$tmp/a.h5" "$tmp/c.h5"; then echo "FAIL: another seed, the same log"; exit 1; fi
"$stc" replay "$tmp/a.h5" --json | grep -q '"mismatches": 0, "first_mismatch": -1, "identical": true' ||
  { echo "FAIL: replay differs"; "$stc" replay "$tmp/a.h5"; exit 1; }
echo ok
