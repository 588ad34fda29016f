#!/usr/bin/env bash
# The controllers of the Ch VI scenarios (scenarios/library/6.*.yaml, fig6.17-*.yaml), made from the plant:
#   1. `stc plant static-map --fit`: the steady map x_LE(φ) at each Re of Table 6.3 (P0 from Re by Table 5.1's
#      ratio, T0 515 °R), fitted on its monotone branch (the map's maximum down to x_LE = 2.5 in) — the forward
#      and the separately regressed inverse cubic of §5.5, and the branch as the command limits;
#   2. the shock-train dynamics kept from the dissertation's ARX Eq 5.26 (data/models/hutzler_eq5_26.yaml): the
#      rig variant's command does not depend on them, only the logged observers do, and a deadbeat observer on
#      an ARX identified from the plant at 1 kHz (poles 0.982–0.986, a zero next to them) has gains of ≈ 1e5
#      (observability condition 9e3) that turn the x residual into amplified noise;
#   3. `stc design`: K_DB, L_s, L_r and CONTROLLER.yaml, K_I 0.0075 (scenarios override it for Table 6.1).
# Run from the repository root after a build; it rewrites data/models/plant_re*.yaml and
# scenarios/library/controllers/plant_re*.yaml.
set -euo pipefail
STC=${STC:-build/default/app/stc}
for spec in "re4.5 14.8" "re5.8 18.81" "re7.0 22.85"; do
  set -- $spec
  "$STC" plant static-map --p0-psia "$2" --t0-R 515 --ramp-deg 9:21:0.25 --x-min-in 2.5 \
    --fit "data/models/plant_$1.yaml" --dynamics data/models/hutzler_eq5_26.yaml --json > /dev/null
  "$STC" design --model "data/models/plant_$1.yaml" -o "scenarios/library/controllers/plant_$1.yaml" > /dev/null
  echo "plant_$1: data/models/plant_$1.yaml, scenarios/library/controllers/plant_$1.yaml"
done
