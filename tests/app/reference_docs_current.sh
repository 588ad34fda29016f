#!/bin/sh
# The generated reference pages (docs/reference/FORMAT.md) are what `stc schema FORMAT` prints today: a change
# to a reader's declarations that is not regenerated fails here. Regenerate with `make reference`.
stc="$1"; src="$2"; rc=0
for f in scenario controller model campaign calibration reduced-model le-template rig run-log; do
  if ! "$stc" schema "$f" | diff -u "$src/docs/reference/$f.md" - > /dev/null; then
    echo "docs/reference/$f.md is stale: run 'make reference'" >&2; rc=1
  fi
done
exit $rc
