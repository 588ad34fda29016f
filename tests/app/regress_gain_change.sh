#!/usr/bin/env bash
# regress_gain_change.sh STC DIR: `stc regress` on a scratch copy of the regression campaign DIR passes as
# committed, fails (exit 1) and names the moved metrics when a controller gain is changed by 20 % (the integral
# scenario's ki, the stack's controller file's ki, the LQG's state weight q_x times 1.44: its LQR gains scale about as
# √(q/r), so about 1.2×), and passes again when restored. (r divided by 1.2, a 10 % gain change, moves lqg_step by less
# than its tolerances: e_RMS −0.008 in against 0.012.)
set -u
stc=$1; src=$2
dir=$(mktemp -d); trap 'rm -rf "$dir"' EXIT
cp "$src"/*.yaml "$src"/baseline.json "$dir"/
fail() { echo "FAIL: $*"; echo "$out"; exit 1; }
regress() { out=$("$stc" regress "$dir/campaign.yaml" --baseline "$dir/baseline.json" -j 2 2>&1); rc=$?; }
regress; [ $rc = 0 ] || fail "the committed campaign does not pass (rc $rc)"
# change FILE SED_EXPR EDITED_PATTERN RUN_LABEL WHAT: +20 % on one gain must be a regression naming RUN_LABEL's
# metrics; the file is restored afterwards.
change() {
  local f="$dir/$1"
  cp "$f" "$dir/keep.yaml"
  sed -i "$2" "$f"
  grep -q "$3" "$f" || fail "the $5 edit did not apply"
  regress; [ $rc = 1 ] || fail "a 20 % $5 change was not a regression (rc $rc)"
  [[ "$out" =~ moved:\ .*$4: ]] || fail "the $5's moved metrics are not named"
  echo "$5 +20 %: $(grep '^moved:' <<< "$out")"
  mv "$dir/keep.yaml" "$f"
}
change integral_step.yaml 's/ki_deg_per_in_s: 1.5/ki_deg_per_in_s: 1.8/' "ki_deg_per_in_s: 1.8" integral_step "integral gain"
change controller.yaml 's/^  ki: 0.0075$/  ki: 0.009/' "^  ki: 0.009$" stack_step "stack gain"
change controller_lqg.yaml 's/weights: {q_x: 1.0,/weights: {q_x: 1.44,/' "q_x: 1.44," lqg_step "LQG state weight"
regress; [ $rc = 0 ] || fail "restoring the gains does not pass (rc $rc)"
echo "PASS"
