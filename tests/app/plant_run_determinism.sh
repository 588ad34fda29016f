#!/usr/bin/env bash
# stc plant run: the same seed gives a byte-identical HDF5 file, another seed a different one.
set -euo pipefail
stc=$1; dir=$(mktemp -d); trap 'rm -rf "$dir"' EXIT
run() { "$stc" plant run --ramp-program 0:17,0.1:19 --duration 0.25 --seed "$1" -o "$dir/$2" > /dev/null; }
run 5 a.h5; run 5 b.h5; run 6 c.h5
cmp -s "$dir/a.h5" "$dir/b.h5" || { echo "FAIL: same seed, different files"; exit 1; }
if cmp -s "$dir/a.h5" "$dir/c.h5"; then echo "FAIL: different seeds, same file"; exit 1; fi
echo ok
