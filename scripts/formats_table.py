#!/usr/bin/env python3
"""Tabulates `divenav inspect --json` outputs (one JSON document per line on stdin) as the
markdown table of docs/benchmarks-formats.md: what DiveNav read next to what the file declares."""
import json
import os
import sys


def f(value, digits=1):
    return "–" if value is None else f"{value:.{digits}f}"


def row(inspection, dive):
    kinds = [fix["kind"] for fix in dive["fixes"]]
    fixes = ", ".join(str(kinds.count(k)) for k in ("entry", "exit", "gps", "site"))
    route = dive.get("route")
    if route:
        route_text = "{}, {} / {}".format(route["points"], f(route["length_m"], 2), f(route.get("declared_length_m"), 2))
        route_end = f(route.get("end_to_next_gps_fix_m"), 2)
    else:
        route_text = "–"
        route_end = "–"
    start = (dive["start_utc"] or "–") + (" (wall clock)" if dive["start_is_local_time"] else "")
    name = os.path.basename(inspection["file"])
    if len(inspection["dives"]) > 1:
        name += " #{}".format(dive["number"])
    cells = [name, inspection["format"], str(len(inspection["dives"])), start,
             "{} / {}".format(f(dive["duration_s"]), f(dive.get("declared_duration_s"))),
             "{} / {}".format(f(dive["max_depth_m"], 2), f(dive.get("declared_max_depth_m"), 2)),
             fixes, route_text, route_end]
    return "| " + " | ".join(cells) + " |"


print("| file | format | dives | start (UTC) | duration read / in file (s) | max depth read / in file (m) "
      "| fixes (entry, exit, gps, site) | route points, length read / in file (m) "
      "| route end to next GPS fix (m) |")
print("|---|---|---|---|---|---|---|---|---|")
for line in sys.stdin:
    inspection = json.loads(line)
    for dive in inspection["dives"]:
        print(row(inspection, dive))
