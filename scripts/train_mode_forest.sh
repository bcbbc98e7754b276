#!/usr/bin/env bash
# The recipe of the shipped learned mode classifier, resources/modes/mode_forest.yml.gz
# (core/modes/learned_mode_classifier): OpenCV's random forest trained by `divenav modes-train`
# on simulated dives of the standard, kick-glide and drag families, phone and mems-good grades,
# seeds 1-12 (72 dives of 2400 s; every 10th 20 Hz feature frame). Deterministic: the same build
# writes the same file (the forest's seed is fixed). Families held out of training, and seeds
# 301-306 of every family, are for reporting only (scripts/modes_classifier_table.sh).
#   scripts/train_mode_forest.sh     (Release build in build/; OUT overrides the file written;
#                                     about 2 CPU-minutes)
source "$(dirname "$0")/common.sh"
OUT=${OUT:-resources/modes/mode_forest.yml.gz}
require_divenav
mkdir -p "$(dirname "$OUT")"
"$DIVENAV" modes-train --families standard,kick-glide,drag --grades phone,mems-good --seeds 1-12 \
  --frame-stride 10 --trees 24 --depth 10 --min-samples 40 --seed 1 --out "$OUT"
