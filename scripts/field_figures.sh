#!/usr/bin/env bash
# The navigation figures of issue 15's table on the simulator's model families, held out from
# development, written to docs/benchmarks-field.md:
#   development (tuning) set: families standard and gaps, seeds 1–10 (session 3: the numerics and
#     the gap model); standard, askew, varying and field, seeds 1–16 (session 4: the mounting
#     state, the stride and current walks, the innovation check); the same in session 5 (the
#     noise model's fit, scripts/ellipse_fit.sh: the stride prior's σ);
#   held-out set, reported here: every family (standard, askew, varying, gaps, anomaly, field,
#     drag, drag-field; docs/simulator.md) on seeds $FIRST_SEED.. never used while developing.
# Each line is `divenav evaluate --family F`: dives reconstructed with entry + exit fixes and with
# the entry fix only (stride then known to 5 %), with and without current, scored against truth
# (RMS error as % of distance, 95 % ellipse coverage, heading RMSE, kick count error).
#   scripts/field_figures.sh            (Release build in build/; SEEDS, FIRST_SEED, DURATION_S,
#                                        GRADES, FAMILIES, OUT_MD override)
set -euo pipefail
cd "$(dirname "$0")/.."
DIVENAV=${DIVENAV:-build/app/divenav}
SEEDS=${SEEDS:-8}
FIRST_SEED=${FIRST_SEED:-3001}
DURATION_S=${DURATION_S:-2400}
GRADES=${GRADES:-phone,mems-good}
FAMILIES=${FAMILIES:-"standard askew varying gaps anomaly field drag drag-field"}
OUT_MD=${OUT_MD:-docs/benchmarks-field.md}

if [ ! -x "$DIVENAV" ]; then
  echo "field_figures.sh: $DIVENAV not built (cmake --build build --target divenav)" >&2
  exit 1
fi
commit=$(git rev-parse --short HEAD 2>/dev/null || echo unknown)
dirty=$(git status --porcelain --untracked-files=no 2>/dev/null | grep -q . && echo " (with uncommitted changes)" || true)
tmp=$(mktemp)
trap 'rm -f "$tmp"' EXIT
{
  echo "# Navigation in field conditions, on held-out model families and seeds (issue 15)"
  echo
  echo "Written by \`scripts/field_figures.sh\` (commit \`$commit\`$dirty); rerun it to check."
  echo "Seeds $FIRST_SEED–$((FIRST_SEED + SEEDS - 1)), ${DURATION_S} s dives at 50 Hz, grades $GRADES."
  echo "The families are described in [simulator.md](simulator.md); development used the families"
  echo "standard, gaps, askew, varying and field on seeds 1–16. Columns as in [benchmarks.md](benchmarks.md):"
  echo "RMS error over all rows as % of the true horizontal path, coverage = fraction of rows whose"
  echo "truth lies inside the 95 % ellipse (aim 0.90–0.98; field conditions 0.85–0.99), median d² ="
  echo "the dives' median squared Mahalanobis distance of the truth (χ²(2) median 1.39 for honest"
  echo "ellipses; below it the ellipses are wider than the errors), heading RMS of the device's heading"
  echo "against the truth."
  echo
} >"$tmp"
for family in $FAMILIES; do
  start=$(date +%s)
  echo "field_figures.sh: family $family ..." >&2
  {
    echo "## $family"
    echo
    echo "\`$DIVENAV evaluate --family $family --seeds $SEEDS --first-seed $FIRST_SEED --duration $DURATION_S --grades $GRADES --quiet\`"
    echo
    "$DIVENAV" evaluate --family "$family" --seeds "$SEEDS" --first-seed "$FIRST_SEED" \
      --duration "$DURATION_S" --grades "$GRADES" --quiet
    echo
    echo "($(($(date +%s) - start)) s)"
    echo
  } >>"$tmp"
done
mkdir -p "$(dirname "$OUT_MD")"
mv "$tmp" "$OUT_MD"
trap - EXIT
echo "field_figures.sh: wrote $OUT_MD" >&2
