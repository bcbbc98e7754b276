#!/usr/bin/env bash
# How fast the window opens a dive, and the longest time its GUI thread does not answer while
# doing so (issue 12; docs/benchmarks-ui.md). Each line comes from `divenav [FILE] --screenshot`,
# which opens the real window, waits until every view has drawn, saves the window and prints the
# time from start to "every view drawn" and the longest GUI-thread stall (an event-loop
# heartbeat every 5 ms, ui/window/stall_watch.*):
#   1. the demo at first start (empty cache: simulation and reconstruction included),
#   2. the demo again (from the cache that run 1 left),
#   3. a 2-hour, 100 Hz phone log (simulated, seed 11, as ui_figures.sh), processed in the window,
#   4. the same dive's track.csv (already processed).
# Needs a Release build with the UI (build/) and an X server:
#   xvfb-run -a -s "-screen 0 1600x1000x24" scripts/ui_load_figures.sh
# DIVENAV_TRACE_STEPS=1 in the environment adds every step's duration and thread (stderr is not
# filtered then: run the divenav line by hand).
source "$(dirname "$0")/common.sh"
OUT=${OUT:-build/ui_load_figures}
SIZE=${SIZE:-1400x900}
require_divenav
require_display 1600x1000x24
cache=$(mktemp -d)
trap 'rm -rf "$cache"' EXIT
long_dive "$OUT/long"
shot() {  # label, then divenav's arguments
  local label=$1
  shift
  printf '%s: ' "$label"
  local start end
  start=$(date +%s.%N)
  XDG_CACHE_HOME="$cache" "$DIVENAV" "$@" --size "$SIZE" 2>&1 | grep -E "^wrote|^divenav" || true
  end=$(date +%s.%N)
  # From the launch (the executable's loading included) to its exit after the picture was saved,
  # which includes a 300 ms pause for the views to settle.
  printf '  launch to exit %.1f s\n' "$(echo "$end - $start" | bc -l)"
}
shot "demo, first start (empty cache)" --screenshot "$OUT/demo_first.png"
shot "demo, cached" --screenshot "$OUT/demo_cached.png"
shot "2-hour log (processed in the window)" "$OUT/long/log.csv" --screenshot "$OUT/long_log.png"
shot "2-hour track.csv" "$OUT/long/track.csv" --screenshot "$OUT/long_track.png"
