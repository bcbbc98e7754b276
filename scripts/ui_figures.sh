#!/usr/bin/env bash
# The window's frame-rate figures of docs/benchmarks-ui.md (issue 5): the 3-D view turning a
# 2-hour, 100 Hz track at 1000x800 on software OpenGL, measured the way the user sees it (the VTK
# scene in the Qt adapter widget, one frame per `frameSwapped`; ui/render/rotation_benchmark).
#   1. while rotating (what the view does during a drag: level of detail + reduced pixels),
#      $RUNS runs, because a shared 2-core VM's frame times vary from run to run;
#   2. the still picture (`--still`: what a cursor move or Play redraws), once;
#   3. every sample at every pixel (`--no-lod`), once.
# Needs a Release build with the UI (build/) and an X server: run under
#   xvfb-run -a -s "-screen 0 1280x1024x24" scripts/ui_figures.sh
source "$(dirname "$0")/common.sh"
OUT=${OUT:-build/ui_figures}
RUNS=${RUNS:-5}
SIZE=${SIZE:-1000x800}
require_divenav
require_display 1280x1024x24
long_dive "$OUT"
echo "| run | mode | track samples | vertices drawn | rendered px | mean fps | median frame ms | slowest ms |"
echo "|---|---|---|---|---|---|---|---|"
row() {  # run label, then the benchmark's options
  local run=$1 label=$2
  shift 2
  "$DIVENAV" render "$OUT/track.csv" --benchmark-rotate --size "$SIZE" "$@" 2>/dev/null |
    awk -v run="$run" -v label="$label" '
      /track samples/ { samples=$3; sub(",", "", samples); drawn=$7; sub(",", "", drawn); px=$NF }
      /mean/ { fps=$2; median=$6; slowest=$9 }
      END { printf "| %s | %s | %s | %s | %s | %s | %s | %s |\n", run, label, samples, drawn, px, fps, median, slowest }'
}
for run in $(seq 1 "$RUNS"); do row "$run" "rotating" --frames 120; done
row 1 "still picture (--still: a quarter-pixel level of detail, full resolution)" --frames 60 --still
row 1 "every sample at every pixel (--no-lod)" --frames 30 --no-lod
