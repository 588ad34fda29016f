#!/usr/bin/env bash
# identify_run_log.sh STC SCENARIO: `stc identify` on a `stc run` log takes x_meas from the logged estimate
# (control/x_meas_in) and x_le from the truth, and says so in MODEL.yaml's output_source; the two models differ.
set -u
stc=$1; scen=$2
dir=$(mktemp -d); trap 'rm -rf "$dir"' EXIT
"$stc" run "$scen" -o "$dir/r.h5" > /dev/null || { echo "FAIL: the run"; exit 1; }
for out in x_meas x_le; do
  "$stc" identify --data "$dir/r.h5" --input phi_meas --output $out --t-start-s 0.5 -o "$dir/$out.yaml" > /dev/null \
    || { echo "FAIL: identify --output $out"; exit 1; }
done
grep -q "output_source: control/x_meas_in" "$dir/x_meas.yaml" || { echo "FAIL: x_meas not from the estimate"; grep output_source "$dir/x_meas.yaml"; exit 1; }
grep -q "output_source: truth/x_le_in" "$dir/x_le.yaml" || { echo "FAIL: x_le not from the truth"; exit 1; }
cmp -s <(grep -A1 "^  coefficients:" "$dir/x_meas.yaml") <(grep -A1 "^  coefficients:" "$dir/x_le.yaml") \
  && { echo "FAIL: the same model from the estimate and from the truth"; exit 1; }
echo PASS
