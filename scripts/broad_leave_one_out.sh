#!/usr/bin/env bash
# Leave-one-trial-out figures of the smoother on BROAD (issue 15: "no setting chosen per BROAD
# trial; report leave-one-trial-out figures"), as a Markdown table on stdout, raw CSV in $OUT.
#
# The smoother's defaults are single values for every log. To measure how much choosing them
# while looking at the six shared trials flatters the figures, this script tunes them the
# honest way: for each trial held out, it picks the grid point with the lowest mean total RMSE
# on the other five, then scores the held-out trial with it. Also shown: the defaults, and the
# per-trial best grid point (what tuning on the trial itself would give — the optimistic bound
# the issue forbids, printed only to size the flattery). $OUT/held_out.csv keeps the per-trial
# figures for scripts/issue15_table.sh.
#
# Grid: $GRID, one "NAME=V1,V2,..." per setting (the names of `divenav help evaluate-attitude`'s
# --ekf), every combination run on every trial. Default: 3 × 3 × 3 = 27 points × 6 trials,
# about 3 minutes on an idle 2-core VM (5 at load 8). REUSE=1 prints the table again from the
# raw CSV of the last run.
source "$(dirname "$0")/common.sh"
BROAD=${BROAD:-$SHARED/broad}
OUT=${OUT:-build/broad_leave_one_out}
GRID=${GRID:-"accel_motion_mps2=0.25,0.5,1.0 accel_excess_gain=0.5,1.0,2.0 mag_heading_sigma_deg=1.0,2.0,4.0"}

require_divenav
shared_present "$BROAD" "the BROAD figures need the six BROAD trials there" || exit 1
mkdir -p "$OUT"

# Every combination of the grid, one line of "--ekf A=x --ekf B=y ..." each.
combinations=("")
for axis in $GRID; do
  name=${axis%%=*}
  values=${axis#*=}
  next=()
  for combination in "${combinations[@]}"; do
    for value in ${values//,/ }; do next+=("$combination --ekf $name=$value"); done
  done
  combinations=("${next[@]}")
done

raw="$OUT/grid.csv"
run_point() {  # POINT_NAME "SETTINGS"
  local point=$1 settings=$2 log truth
  for log in "$BROAD"/[0-9][0-9]_*.csv.gz; do
    case "$log" in *.truth.csv.gz) continue ;; esac
    truth="${log%.csv.gz}.truth.csv.gz"
    [ -f "$truth" ] || continue
    # shellcheck disable=SC2086  # the settings are separate words on purpose
    "$DIVENAV" evaluate-attitude "$log" "$truth" --method smoother --format csv --no-header \
      $settings | awk -F, -v p="$point" -v s="${settings# }" '{print p "," s "," $1 "," $3 "," $4 "," $5}' >>"$raw"
  done
}
if [ -n "${REUSE:-}" ] && [ -s "$raw" ]; then
  echo "$SCRIPT_NAME: REUSE set: the table from $raw, not rerun" >&2
else
  echo "$SCRIPT_NAME: defaults and ${#combinations[@]} grid points" >&2
  echo "point,settings,trial,total_deg,heading_deg,inclination_deg" >"$raw"
  run_point default ""
  for i in "${!combinations[@]}"; do run_point "grid$i" "${combinations[$i]}"; done
fi

python3 - "$raw" "$GRID" "$DIVENAV" "$OUT/held_out.csv" <<'PY'
import csv, sys
from collections import defaultdict
raw, grid, divenav, held_out_csv = sys.argv[1:]
total = defaultdict(dict)  # point -> trial -> total RMSE
settings = {}
for row in csv.DictReader(open(raw)):
    total[row['point']][row['trial']] = float(row['total_deg'])
    settings[row['point']] = row['settings'].replace('--ekf ', '').replace(' ', ', ') or 'defaults'
trials = sorted(total['default'])
points = [p for p in total if p != 'default' and set(total[p]) == set(trials)]
def mean(values):
    values = list(values)
    return sum(values) / len(values)
held_out, chosen, per_trial_best = {}, {}, {}
for trial in trials:
    others = [t for t in trials if t != trial]
    best = min(points, key=lambda p: mean(total[p][t] for t in others))
    chosen[trial] = best
    held_out[trial] = total[best][trial]
    per_trial_best[trial] = min(total[p][trial] for p in points)
with open(held_out_csv, 'w') as out:
    out.write('trial,defaults_deg,held_out_deg,tuned_on_trial_deg\n')
    for trial in trials:
        out.write(f'{trial},{total["default"][trial]:.3f},{held_out[trial]:.3f},'
                  f'{per_trial_best[trial]:.3f}\n')
undisturbed = [t for t in trials if 'undisturbed' in t]
disturbed = [t for t in trials if 'undisturbed' not in t]
print('## BROAD, smoother: leave-one-trial-out tuning (total RMSE, degrees)')
print()
print(f'command: scripts/broad_leave_one_out.sh (grid: `{grid}`, {len(points)} points; '
      f'each point: `{divenav} evaluate-attitude TRIAL.csv.gz TRIAL.truth.csv.gz --method smoother '
      '--ekf NAME=VALUE ...`)')
print()
print('| trial | defaults | held out (point chosen on the other five) | point chosen | tuned on the trial itself (optimistic bound) |')
print('|---|---|---|---|---|')
for trial in trials:
    print(f'| {trial} | {total["default"][trial]:.2f} | {held_out[trial]:.2f} | '
          f'{settings[chosen[trial]]} | {per_trial_best[trial]:.2f} |')
for label, group in (('undisturbed', undisturbed), ('disturbed', disturbed), ('all six', trials)):
    if not group:
        continue
    print(f'| **mean, {label}** | **{mean(total["default"][t] for t in group):.2f}** | '
          f'**{mean(held_out[t] for t in group):.2f}** | | {mean(per_trial_best[t] for t in group):.2f} |')
PY
