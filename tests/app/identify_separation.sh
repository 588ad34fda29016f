#!/bin/bash
# `stc identify` warns when the two-stage Hammerstein's first stage is far from rank one: an APRBS over 0.4 deg
# (the cubic comes out with coefficients of 1e5) warns and says what to use instead; --static-method regress and an
# APRBS over 4 deg (the library's run 5.17) do not.
set -euo pipefail
stc="$1"; src="$2"
w=$(mktemp -d); trap 'rm -rf "$w"' EXIT
cat > "$w/narrow.yaml" <<YAML
name: narrow
seed: 3
duration_s: 10.0
operating_point: {p0_psia: 23.6, t0_R: 520}
run_sequence: {tare_s: 1.0, tare_deg: 0}
ramp_program: {type: aprbs, levels_deg: [18.8, 18.9, 19.0, 19.1, 19.2], hold_s: 0.1}
measurement: {method: rise_50}
output: {truth: false}
YAML
"$stc" run "$w/narrow.yaml" -o "$w/narrow.h5" --no-progress > /dev/null
id() { "$stc" identify --data "$1" --input phi_meas --output x_meas --na 2 --nb 2 --nk 1 --t-start-s "$2" \
         -o "$w/m.yaml" --json "${@:3}"; }
id "$w/narrow.h5" 1.3 > "$w/narrow.json" 2> "$w/narrow.txt"
grep -q "identify: warning: the first stage is far from rank one (sigma_1 share 0\.9[0-9]* < 0.995).*--static-method regress" \
  "$w/narrow.txt" || { cat "$w/narrow.txt"; echo "no warning on a 0.4 deg APRBS"; exit 1; }
grep -q '"static_warning": "the first stage is far from rank one' "$w/narrow.json" || { echo "no static_warning"; exit 1; }
id "$w/narrow.h5" 1.3 --static-method regress > /dev/null 2> "$w/regress.txt"
[ ! -s "$w/regress.txt" ] || { cat "$w/regress.txt"; echo "regress warned"; exit 1; }
sed 's/^seed: .*/seed: 517\noutput: {truth: false}/' "$src/scenarios/library/5.17.yaml" > "$w/wide.yaml"
"$stc" run "$w/wide.yaml" -o "$w/wide.h5" --no-progress > /dev/null
id "$w/wide.h5" 2.3 > "$w/wide.json" 2> "$w/wide.txt"
[ ! -s "$w/wide.txt" ] || { cat "$w/wide.txt"; echo "warned on the library's APRBS"; exit 1; }
grep -q "static_warning" "$w/wide.json" && { echo "static_warning on the library's APRBS"; exit 1; }
echo "identify separation warning: ok"
