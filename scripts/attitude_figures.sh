#!/usr/bin/env bash
# The orientation methods' figures of docs/benchmarks-attitude.md (issue 6), as Markdown tables on
# stdout, with the raw CSV kept in $OUT:
#   1. BROAD (../shared/data/broad, six trials with optical truth): total / heading / inclination
#      RMSE per trial and method (`divenav evaluate-attitude LOG TRUTH --method all`), and the
#      averages over the undisturbed (02, 07, 10, 16) and disturbed (24, 32) trials;
#   2. simulated dives: heading RMSE per method over $SEEDS seeds × ideal / mems-good / phone,
#      after the device calibration `divenav process` applies (`evaluate-attitude --calibrate`),
#      with the simulated site's declination;
#   3. speed: CPU ns per log row of each method (build/benchmarks/attitude_benchmark).
# Needs a Release build (build/). Takes a few minutes on the project VM.
source "$(dirname "$0")/common.sh"
BENCHMARK=${BENCHMARK:-build/benchmarks/attitude_benchmark}
BROAD=${BROAD:-$SHARED/broad}
OUT=${OUT:-build/attitude_figures}
SEEDS=${SEEDS:-10}
DURATION_S=${DURATION_S:-900}
GRADES=${GRADES:-"ideal mems-good phone"}

require_divenav
shared_present "$BROAD" "the BROAD figures need the six BROAD trials there" || exit 1
mkdir -p "$OUT"

# --- 1. BROAD -------------------------------------------------------------------------------
echo "## BROAD trials: RMSE in degrees (total / heading / inclination)"
echo
echo "command: $DIVENAV evaluate-attitude \$BROAD/NN_*.csv.gz \$BROAD/NN_*.truth.csv.gz --method all --format csv"
echo
broad_csv="$OUT/broad.csv"
header=""
: >"$broad_csv"
for log in "$BROAD"/[0-9][0-9]_*.csv.gz; do
  case "$log" in *.truth.csv.gz) continue ;; esac
  truth="${log%.csv.gz}.truth.csv.gz"
  [ -f "$truth" ] || continue
  "$DIVENAV" evaluate-attitude "$log" "$truth" --method all --format csv $header >>"$broad_csv"
  header="--no-header"
done
if [ ! -s "$broad_csv" ]; then
  echo "attitude_figures.sh: no BROAD trial with a truth file in $BROAD" >&2
  exit 1
fi
awk -F, 'NR == 1 { next }
  {
    trial = substr($1, 1, 2); method = $2
    if (!(trial in seen_trial)) { seen_trial[trial] = 1; trials[++nt] = trial; name[trial] = $1 }
    if (!(method in seen_method)) { seen_method[method] = 1; methods[++nm] = method }
    cell[trial, method] = sprintf("%.2f / %.2f / %.2f", $3, $4, $5)
    group = (trial == "24" || trial == "32") ? "disturbed" : "undisturbed"
    for (k = 3; k <= 5; ++k) sum[group, method, k] += $k
    count[group, method] += 1
  }
  END {
    printf "| trial |"; for (m = 1; m <= nm; ++m) printf " %s |", methods[m]; printf "\n"
    printf "|---|"; for (m = 1; m <= nm; ++m) printf "---|"; printf "\n"
    for (t = 1; t <= nt; ++t) {
      printf "| %s |", name[trials[t]]
      for (m = 1; m <= nm; ++m) printf " %s |", cell[trials[t], methods[m]]
      printf "\n"
    }
    split("undisturbed disturbed", groups, " ")
    for (g = 1; g <= 2; ++g) {
      printf "| **mean, %s** |", groups[g]
      for (m = 1; m <= nm; ++m) {
        n = count[groups[g], methods[m]]
        if (n == 0) { printf " – |"; continue }
        printf " **%.2f** / %.2f / %.2f |", sum[groups[g], methods[m], 3] / n,
          sum[groups[g], methods[m], 4] / n, sum[groups[g], methods[m], 5] / n
      }
      printf "\n"
    }
  }' "$broad_csv"
echo

# --- 2. Simulated dives ---------------------------------------------------------------------
echo "## Simulated dives: heading RMSE in degrees, mean / median / worst over $SEEDS seeds"
echo
echo "command per dive: $DIVENAV simulate --scenario dive --seed S --grade G --duration $DURATION_S --out DIR;"
echo "$DIVENAV evaluate-attitude DIR/log.csv DIR/truth.csv --method all --calibrate --declination D --format csv"
echo "(D: the site's declination from DIR/sensors.json)"
echo
sim_csv="$OUT/simulated.csv"
echo "grade,seed,method,total_deg,heading_deg,inclination_deg" >"$sim_csv"
for grade in $GRADES; do
  for seed in $(seq 1 "$SEEDS"); do
    dir="$OUT/sim/$grade-$seed"
    "$DIVENAV" simulate --scenario dive --seed "$seed" --grade "$grade" --duration "$DURATION_S" \
      --out "$dir" >/dev/null
    declination=$(sed -n 's/.*"declination_deg": *\([-0-9.eE+]*\).*/\1/p' "$dir/sensors.json")
    "$DIVENAV" evaluate-attitude "$dir/log.csv" "$dir/truth.csv" --method all --calibrate \
      --declination "${declination:-0}" --format csv --no-header 2>/dev/null |
      awk -F, -v grade="$grade" -v seed="$seed" '{ printf "%s,%s,%s,%s,%s,%s\n", grade, seed, $2, $3, $4, $5 }' \
        >>"$sim_csv"
    rm -f "$dir/log.csv" "$dir/truth.csv"  # large; sensors.json stays as the record
  done
done
# Median via sort: one line per (grade, method) with the sorted heading RMSEs.
awk -F, 'NR == 1 { next }
  {
    if (!(($1) in seen_grade)) { seen_grade[$1] = 1; grades[++ng] = $1 }
    if (!(($3) in seen_method)) { seen_method[$3] = 1; methods[++nm] = $3 }
    key = $1 SUBSEP $3; n[key] += 1; v[key, n[key]] = $5; s[key] += $5
  }
  END {
    printf "| grade |"; for (m = 1; m <= nm; ++m) printf " %s |", methods[m]; printf "\n"
    printf "|---|"; for (m = 1; m <= nm; ++m) printf "---|"; printf "\n"
    for (g = 1; g <= ng; ++g) {
      printf "| %s |", grades[g]
      for (m = 1; m <= nm; ++m) {
        key = grades[g] SUBSEP methods[m]; k = n[key]
        for (i = 1; i <= k; ++i) a[i] = v[key, i]
        for (i = 2; i <= k; ++i) { x = a[i]; j = i - 1; while (j >= 1 && a[j] > x) { a[j + 1] = a[j]; --j } a[j + 1] = x }
        median = (k % 2) ? a[(k + 1) / 2] : 0.5 * (a[k / 2] + a[k / 2 + 1])
        printf " %.2f / %.2f / %.2f |", s[key] / k, median, a[k]
      }
      printf "\n"
    }
  }' "$sim_csv"
echo

# --- 3. Speed -------------------------------------------------------------------------------
echo "## Speed: CPU time per log row (184,000-row synthetic log, all sensors every row)"
echo
if [ ! -x "$BENCHMARK" ]; then
  echo "($BENCHMARK not built: Google Benchmark missing at configure time)"
  exit 0
fi
echo "command: $BENCHMARK --benchmark_repetitions=3 --benchmark_report_aggregates_only=true"
echo
"$BENCHMARK" --benchmark_repetitions=3 --benchmark_report_aggregates_only=true \
  --benchmark_format=csv 2>/dev/null >"$OUT/benchmark.csv"
echo "| method | CPU ns per row (median of 3) | CPU ms per run | wall ms per run |"
echo "|---|---|---|---|"
awk -F, '$1 ~ /_median"$/ {
    name = $1; gsub(/"|BM_Attitude\/|_median/, "", name); gsub(/_/, "-", name)
    rows = $8; gsub(/[^0-9]/, "", rows)
    printf "| %s | %.0f | %.1f | %.1f |\n", name, $4 * 1e6 / rows, $4, $3
  }' "$OUT/benchmark.csv"
