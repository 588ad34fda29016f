#!/usr/bin/env bash
# regress_gain_change.sh STC DIR: `stc regress` on a scratch copy of the regression campaign DIR passes as
# committed, fails (exit 1) and names the moved metrics when a controller gain is changed by 20 % (the integral
# scenario's ki, then the stack's controller file's ki), and passes again when the gain is restored.
set -u
stc=$1; src=$2
dir=$(mktemp -d); trap 'rm -rf "$dir"' EXIT
cp "$src"/*.yaml "$src"/baseline.json "$dir"/
fail() { echo "FAIL: $*"; echo "$out"; exit 1; }
regress() { out=$("$stc" regress "$dir/campaign.yaml" --baseline "$dir/baseline.json" -j 2 2>&1); rc=$?; }
regress; [ $rc = 0 ] || fail "the committed campaign does not pass (rc $rc)"
cp "$dir/integral_step.yaml" "$dir/keep.yaml"
sed -i 's/ki_deg_per_in_s: 1.5/ki_deg_per_in_s: 1.8/' "$dir/integral_step.yaml"   # +20 %
grep -q "ki_deg_per_in_s: 1.8" "$dir/integral_step.yaml" || fail "the edit did not apply"
regress; [ $rc = 1 ] || fail "a 20 % integral gain change was not a regression (rc $rc)"
[[ "$out" =~ moved:\ .*integral_step: ]] || fail "the moved metrics are not named"
echo "integral ki +20 %: $(grep '^moved:' <<< "$out")"
mv "$dir/keep.yaml" "$dir/integral_step.yaml"
cp "$dir/controller.yaml" "$dir/keep.yaml"
sed -i 's/^  ki: 0.0075$/  ki: 0.009/' "$dir/controller.yaml"   # +20 %
grep -q "^  ki: 0.009$" "$dir/controller.yaml" || fail "the controller edit did not apply"
regress; [ $rc = 1 ] || fail "a 20 % stack gain change was not a regression (rc $rc)"
[[ "$out" =~ moved:\ .*stack_step: ]] || fail "the stack's moved metrics are not named"
echo "stack ki +20 %: $(grep '^moved:' <<< "$out")"
mv "$dir/keep.yaml" "$dir/controller.yaml"
regress; [ $rc = 0 ] || fail "restoring the gains does not pass (rc $rc)"
echo "PASS"
