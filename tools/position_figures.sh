#!/usr/bin/env bash
# Regenerates every figure of docs/benchmarks-position.md: drift theory against Monte Carlo,
# integration-scheme orders (divenav drift), and the foot-mounted loop closures
# (divenav process --platform foot). Usage: tools/position_figures.sh [OUT_DIR]
# Needs a build (./run.sh build) and, for the walks, ../shared/data/xio.
source "$(dirname "$0")/../scripts/common.sh"
OUT=${1:-out/position}
XIO=$SHARED/xio
require_divenav
mkdir -p "$OUT"

echo "== divenav drift (defaults: eps 1e-3, 7200 s, 1000 runs at 10 Hz; gyro 0.01 deg/s/rtHz, 0.01 deg/s bias; 0.5 m/s)"
"$DIVENAV" drift --out "$OUT/drift"

shared_present "$XIO" "foot-mounted walk figures skipped" || exit 0
# One row per (walk, variant): 3-D and horizontal loop-closure error, path, 1-sigma, Mahalanobis².
summary() {
  awk -v walk="$1" -v variant="$2" '
    /horizontal path length/ { path = $4 }
    /final displacement/ { d3 = $3; pct = $6; gsub(/\(/, "", pct); h = $10; v = $13 }
    /1-sigma ellipse/ { major = $5; m2 = $11 }
    END { printf "| %s | %s | %s | %s %% | %s | %s | %s | %s | %s |\n", walk, variant, d3, pct, h, v, path, major, m2 }'
}
echo
echo "== divenav process --platform foot on the x-io walks (mm; path m)"
echo "| walk | variant | 3-D | of path | horizontal | vertical | path | 1-sigma major | Mahalanobis^2 |"
echo "|---|---|---|---|---|---|---|---|---|"
for walk in short long; do
  log="$XIO/gait_${walk}_walk.csv.gz"
  "$DIVENAV" process "$log" --platform foot --out "$OUT/foot_$walk" | summary "$walk" "default"
done
echo
for walk in short long; do
  echo "== divenav process $XIO/gait_${walk}_walk.csv.gz --platform foot"
  "$DIVENAV" process "$XIO/gait_${walk}_walk.csv.gz" --platform foot --out "$OUT/foot_$walk"
done
