#!/usr/bin/env bash
# The plant's figures under validation/figures/ (validation/README.md, docs/cli/plant.md), from plant-only runs
# with the shipped calibration's unsteadiness (stc plant run --noise on):
#   plant_step_17_19.png         the 17 -> 19 deg ramp step at P0 23.64 psia, 1 kHz (plot_step.py)
#   plant_spectra_10khz_17deg.png  17 deg held at 10 kHz: station spectra and sigma (plot_spectra.py)
# Run from the repository root after a build; rerun whenever data/plant_calibration.yaml changes.
set -euo pipefail
STC=${STC:-build/default/app/stc}
PY=${PYTHON:-/usr/bin/python3}
WORK=${WORK:-build/default/figures}
mkdir -p "$WORK"
"$STC" plant run --ramp-program 0:17,1:19 --duration 2.5 --seed 1 -o "$WORK/step.h5" > /dev/null
"$PY" validation/plots/plot_step.py "$WORK/step.h5" validation/figures/plant_step_17_19.png --t0 0.8 --t1 2.0
"$STC" plant run --ramp-program 0:17 --duration 3 --rate-hz 10000 --seed 1 -o "$WORK/spectra.h5" > /dev/null
"$PY" validation/plots/plot_spectra.py "$WORK/spectra.h5" validation/figures/plant_spectra_10khz_17deg.png
echo "validation/figures/plant_step_17_19.png validation/figures/plant_spectra_10khz_17deg.png"
