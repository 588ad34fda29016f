#!/bin/sh
# A clone alone explains the project: no source, script, scenario or page refers to files outside the
# repository — the development notes that once stood in a sibling folder, by that folder's name or by the notes'
# upper-case file names. The patterns are assembled from parts so that this file does not match itself.
src="$1"
cd "$src" || exit 2
sibling="sha""red"
notes="PHYS""ICS|REFER""ENCE|DES""IGN|NO""TES"
pattern="\.\./$sibling|(^|[^a-z/])$sibling/(seed|[A-Z]+\.md)|(^|[^/A-Za-z_])($notes)\.md"
hits=$(grep -rnIE "$pattern" --exclude-dir=build --exclude-dir=.git . 2>/dev/null)
if [ -n "$hits" ]; then
  echo "references outside the repository:" >&2
  echo "$hits" >&2
  exit 1
fi
