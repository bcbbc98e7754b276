#!/usr/bin/env bash
# Renders the hicolor PNG sizes of the application icon from its SVG (librsvg2-bin). The PNGs are
# committed (about 40 kB in all) so a build needs no SVG renderer; rerun this after editing the SVG.
set -euo pipefail
cd "$(dirname "$0")/../resources/icons/hicolor"
for size_px in 16 32 48 64 128 256; do
  mkdir -p "${size_px}x${size_px}/apps"
  rsvg-convert -w "$size_px" -h "$size_px" scalable/apps/divenav.svg \
    -o "${size_px}x${size_px}/apps/divenav.png"
done
