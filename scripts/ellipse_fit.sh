#!/usr/bin/env bash
# The development fit of the dead reckoning's noise model (docs/position.md, "Calibration of the
# ellipses"): coverage and median squared Mahalanobis distance (honest: 1.39) of the 95 %
# ellipses on the development families and seeds, for a grid of the stride prior's σ and the
# current's random walk. Development only: seeds 1–16, families standard askew varying field;
# the held-out figures are scripts/field_figures.sh (seeds 3001+).
#   scripts/ellipse_fit.sh   (STRIDE_SIGMAS, CURRENT_WALKS, FAMILIES, SEEDS, RATE_HZ override;
#                             12.5 Hz keeps the kicks and takes a quarter of 50 Hz's time)
set -euo pipefail
cd "$(dirname "$0")/.."
DIVENAV=${DIVENAV:-build/app/divenav}
STRIDE_SIGMAS=${STRIDE_SIGMAS:-"0.17 0.12 0.087"}
CURRENT_WALKS=${CURRENT_WALKS:-"2e-3 1.6e-3 1.3e-3"}
FAMILIES=${FAMILIES:-"standard askew varying field"}
SEEDS=${SEEDS:-16}
RATE_HZ=${RATE_HZ:-12.5}
for walk in $CURRENT_WALKS; do
  for sigma in $STRIDE_SIGMAS; do
    for family in $FAMILIES; do
      echo "## current walk $walk m/s/√s, stride prior σ $sigma m, family $family"
      echo
      "$DIVENAV" evaluate --family "$family" --seeds "$SEEDS" --first-seed 1 --rate "$RATE_HZ" \
        --grades phone,mems-good --stride-sigma "$sigma" --current-walk "$walk" --quiet
      echo
    done
  done
done
