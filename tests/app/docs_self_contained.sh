#!/bin/sh
# A clone alone explains the project: no source, script, scenario or page refers to files outside the
# repository (the development notes that stood beside it, by their upper-case names or by ../shared).
src="$1"
cd "$src" || exit 2
hits=$(grep -rnIE '\.\./shared|(^|[^a-z/])shared/(seed|[A-Z]+\.md)|(^|[^/A-Za-z_])(PHYSICS|REFERENCE|DESIGN|NOTES)\.md' \
  --exclude-dir=build --exclude-dir=.git --exclude=docs_self_contained.sh . 2>/dev/null)
if [ -n "$hits" ]; then
  echo "references outside the repository:" >&2
  echo "$hits" >&2
  exit 1
fi
