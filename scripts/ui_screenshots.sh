#!/usr/bin/env bash
# The screenshots in docs/screenshots (issue 12): the real window on the demo dive at 1280x800
# and 1600x1000 (`divenav --screenshot`, which waits until every view has drawn), each view
# alone at 640x400 (`divenav render demo`), and the planning mode (docs/planner.md): the example
# plan alone at 1280x800 and 1400x900, and over its own rehearsal at 1400x900. Look at them before committing them: they are what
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
plan=docs/examples/plan_square.json
for size in 1280x800 1400x900; do
  "$DIVENAV" --plan "$plan" --screenshot "$OUT/planner_$size.png" --size "$size" | grep -E "^wrote"
done
"$DIVENAV" plan "$plan" --out "$views/plan" --rehearse >/dev/null
"$DIVENAV" "$views/plan/rehearsal/track.csv" --plan "$plan" \
  --screenshot "$OUT/planner_over_rehearsal_1400x900.png" --size 1400x900 | grep -E "^wrote"
"$DIVENAV" render demo --out "$views/render" --size 640x400 | grep -E "^wrote"
for png in "$views"/render/*.png; do cp "$png" "$OUT/render_$(basename "$png")"; done
