#!/usr/bin/env bash
# The dive-log readers on every real file of ../shared/data/formats (docs/benchmarks-formats.md):
# `divenav inspect --json` per file, tabulated next to the figures the file itself declares
# (header depth/duration, Suunto's DiveRouteDistance, UDDF's greatestdepth/diveduration, ...).
# Usage: scripts/formats_table.sh > table.md
set -euo pipefail
cd "$(dirname "$0")/.."
DIVENAV=${DIVENAV:-build/app/divenav}
SHARED=${SHARED:-../shared/data}
if [ ! -d "$SHARED/formats" ]; then
  echo "formats_table.sh: $SHARED/formats not present (a plain clone has no shared data)" >&2
  exit 0
fi
inspections=()
for file in "$SHARED"/formats/subsurface/* "$SHARED"/formats/seacraft/*; do
  inspections+=("$("$DIVENAV" inspect "$file" --json | python3 -c 'import json,sys; print(json.dumps(json.load(sys.stdin)))')")
done
printf '%s\n' "${inspections[@]}" | python3 scripts/formats_table.py
