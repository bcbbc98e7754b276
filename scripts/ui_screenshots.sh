#!/usr/bin/env bash
# The screenshots in docs/screenshots (issue 12): the real window on the demo dive at 1280x800
# and 1600x1000 (`divenav --screenshot`, which waits until every view has drawn), and each view
# alone at 640x400 (`divenav render demo`). Look at them before committing them: they are what
# the legibility tests cannot see (tests/ui/legibility_test.cpp, chart_legibility_test.cpp).
# Needs a Release build with the UI and an X server large enough for the window:
#   xvfb-run -a -s "-screen 0 1920x1200x24" scripts/ui_screenshots.sh
source "$(dirname "$0")/common.sh"
OUT=${OUT:-docs/screenshots}
require_divenav
require_display 1920x1200x24
mkdir -p "$OUT"
for size in 1280x800 1600x1000; do
  "$DIVENAV" --screenshot "$OUT/window_$size.png" --size "$size" | grep -E "^wrote"
done
views=$(mktemp -d)
trap 'rm -rf "$views"' EXIT
"$DIVENAV" render demo --out "$views" --size 640x400 | grep -E "^wrote"
for png in "$views"/*.png; do cp "$png" "$OUT/render_$(basename "$png")"; done
