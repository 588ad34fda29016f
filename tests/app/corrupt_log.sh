#!/bin/sh
# corrupt_log.sh STC: a run log with bytes overwritten at 60 spread offsets (a bit-flipped disk, a half-copied file)
# never crashes the readers: `stc summary`, `stc export` and `stc measure` each end with 0, 1 or 2 (an error
# message, not an abort or a segfault).
stc="$1"
dir=$(mktemp -d) || exit 2
trap 'rm -rf "$dir"' EXIT
"$stc" plant run --ramp-program 0:0,0.3:17.5 --duration 0.8 --seed 3 -o "$dir/good.h5" > /dev/null || exit 1
size=$(stat -c %s "$dir/good.h5")
fails=0
i=0
while [ $i -lt 60 ]; do
  # Offsets spread over the file (the superblock, the object headers, the chunks), 8 bytes of 0xff at each.
  off=$(( (i * 7919 * 131) % size ))
  cp "$dir/good.h5" "$dir/bad.h5"
  printf '\377\377\377\377\377\377\377\377' | dd of="$dir/bad.h5" bs=1 seek="$off" conv=notrunc 2> /dev/null
  for cmd in "summary $dir/bad.h5" "export $dir/bad.h5 --csv $dir/csv" "measure $dir/bad.h5 --method rise_50"; do
    # shellcheck disable=SC2086
    "$stc" $cmd > /dev/null 2>&1
    rc=$?
    if [ $rc -gt 2 ]; then
      echo "FAIL: offset $off: stc $cmd ended with $rc (a crash)" >&2
      fails=$((fails + 1))
    fi
  done
  i=$((i + 1))
done
[ $fails -eq 0 ] || exit 1
echo "60 corrupted logs, 180 reads, no crash"
