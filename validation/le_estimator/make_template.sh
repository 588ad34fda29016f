#!/bin/bash
# Identifies the shipped LE templates of the template method from the plant: the 10 kHz one
# (data/le_template.yaml) from four APRBS runs at P0 15, 20, 24.45 and 27 psia, and the control loop's 1 kHz one
# (data/le_template_1khz.yaml) from 1 kHz runs at P0 15, 19 and 24.45 psia (the Ch VI runs span 14.8-23.3; the
# filter is tuned at the rate it runs).
# Usage: validation/le_estimator/make_template.sh [STC] [WORK]    (defaults: build/default/app/stc, /tmp/stc-le)
set -euo pipefail
cd "$(dirname "$0")/../.."
STC=${1:-build/default/app/stc}
WORK=${2:-/tmp/stc-le}
mkdir -p "$WORK"
for s in train-re4.5 train train-low-re train-high-re train-1khz train-1khz-re4.5 train-1khz-re5.8; do
  "$STC" run validation/le_estimator/scenarios/$s.yaml -o "$WORK/$s.h5" --no-progress > /dev/null
done
"$STC" identify template "$WORK/train-re4.5.h5" "$WORK/train.h5" "$WORK/train-low-re.h5" "$WORK/train-high-re.h5" \
  -o data/le_template.yaml
"$STC" identify template "$WORK/train-1khz-re4.5.h5" "$WORK/train-1khz-re5.8.h5" "$WORK/train-1khz.h5" \
  -o data/le_template_1khz.yaml
