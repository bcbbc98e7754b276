#!/usr/bin/env bash
# The signal layer on the real recordings in ../shared/data (docs/benchmarks-signal.md):
# rest segments, gyro bias, magnetometer calibration (or its refusal) and noise figures of each
# file, as `divenav calibrate` reports them, then the tests that compare with the recordings'
# own references (BROAD's optical "moving" flag, x-io stride counts).
source "$(dirname "$0")/common.sh"
require_divenav
shared_present "$SHARED" || exit 0
for file in "$SHARED"/xio/*.csv.gz "$SHARED"/broad/*[AB].csv.gz "$SHARED"/broad/32_*1cm.csv.gz; do
  echo "=== $(basename "$file")"
  "$DIVENAV" calibrate "$file" --min-static 20
done
build/tests/divenav_tests --gtest_filter='SignalRealData.*:MagCalibration.Real*:GyroBias.Real*'
