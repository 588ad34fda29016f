#!/usr/bin/env bash
# sweep_equivalence.sh STC [STC_MPI] CAMPAIGN: the same campaign threaded (2 threads), in 3 shards merged, under
# `mpirun -n 2` (when STC_MPI is given) and run by run alone (--run K) gives the same rows bit for bit; a
# second sweep into the same file resumes (runs nothing).
set -eu
stc=$1; mpi=$2; campaign=$3
dir=$(mktemp -d); trap 'rm -rf "$dir"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
"$stc" sweep "$campaign" -o "$dir/threads.h5" -j 2 --quiet > "$dir/threads.txt"
grep -q "ran 8 (skipped 0 present)" "$dir/threads.txt" || fail "threaded sweep did not run 8: $(cat "$dir/threads.txt")"
"$stc" sweep "$campaign" -o "$dir/threads.h5" -j 2 --quiet | grep -q "ran 0 (skipped 8 present)" || fail "resume re-ran runs"
for i in 0 1 2; do "$stc" sweep "$campaign" --shard $i/3 -o "$dir/shard$i.h5" --quiet > /dev/null; done
"$stc" sweep merge "$dir/shard0.h5" "$dir/shard1.h5" "$dir/shard2.h5" -o "$dir/merged.h5" > /dev/null
"$stc" sweep diff "$dir/merged.h5" "$dir/threads.h5" || fail "shards merged differ from the threaded run"
"$stc" sweep diff "$dir/threads.h5" "$dir/merged.h5" || fail "threaded rows missing from the merge"
cmp -s "$dir/merged.h5" "$dir/threads.h5" || fail "merged and threaded files are not byte-identical"
if [ -n "$mpi" ]; then
  mpirun --allow-run-as-root --oversubscribe -n 2 "$mpi" sweep "$campaign" -o "$dir/mpi.h5" --quiet > "$dir/mpi.txt" \
    || fail "mpirun failed: $(cat "$dir/mpi.txt")"
  grep -q "on 2 MPI ranks" "$dir/mpi.txt" || fail "not 2 ranks: $(cat "$dir/mpi.txt")"
  "$stc" sweep diff "$dir/threads.h5" "$dir/mpi.h5" || fail "MPI rows differ from the threaded run"
fi
"$stc" sweep "$campaign" --run 5 -o "$dir/one.h5" --quiet > /dev/null
"$stc" sweep diff "$dir/one.h5" "$dir/threads.h5" || fail "run 5 replayed alone differs from its row"
echo "PASS"
