#!/usr/bin/env bash
# Writes the calibration data sets in this folder and the calibrate tool's
# output on each (the *.calibrate.json files). Run from the repository root
# after `bash scripts/setup.sh --all`:
#   bash notebooks_data/calibration/make_data.sh
# Each log carries its truth in its '#' comment lines.
set -euo pipefail
cd "$(dirname "$0")"
bin=../../build/bin/lynxstack

# From the simulator: 10 s of red's sensing, camera preset and exact.
$bin sim --seed 1 --duration 10 --sensing camera --log sim_seed1_camera_10s.csv > /dev/null
$bin sim --seed 2 --duration 10 --sensing exact --log sim_seed2_exact_10s.csv > /dev/null
# Synthetic: Gaussian noise; 10 % outliers of 5 cm and a block lifted at 6 s.
$bin synthlog --seed 3 --omega 0.5 --duration 10 --out synthetic_gaussian.csv > /dev/null
$bin synthlog --seed 4 --omega 0.8 --cx 0.004 --cy -0.002 --duration 10 --outliers 0.1 \
  --remove-block-at 6 --out synthetic_outliers_removed.csv > /dev/null

for log in sim_seed1_camera_10s sim_seed2_exact_10s synthetic_gaussian synthetic_outliers_removed; do
  $bin calibrate --json "$log.csv" > "$log.calibrate.json"
done
