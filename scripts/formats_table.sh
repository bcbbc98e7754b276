#!/usr/bin/env bash
# The dive-log readers on every real file of ../shared/data/formats (docs/benchmarks-formats.md):
# `divenav inspect --json` per file, tabulated next to the figures the file itself declares
# (header depth/duration, Suunto's DiveRouteDistance, UDDF's greatestdepth/diveduration, ...).
# Usage: scripts/formats_table.sh > table.md
source "$(dirname "$0")/common.sh"
require_divenav
shared_present "$SHARED/formats" || exit 0
inspections=()
for file in "$SHARED"/formats/subsurface/* "$SHARED"/formats/seacraft/*; do
  inspections+=("$("$DIVENAV" inspect "$file" --json | python3 -c 'import json,sys; print(json.dumps(json.load(sys.stdin)))')")
done
printf '%s\n' "${inspections[@]}" | python3 scripts/formats_table.py
