# The prelude every figure script sources (`source "$(dirname "$0")/common.sh"`, or
# `../scripts/common.sh` from tools/): the repository root as the working folder, the program and
# the shared data they run on (both overridable: DIVENAV=..., SHARED=...), and the checks and the
# long test dive they have in common. Not executable on its own.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
DIVENAV=${DIVENAV:-build/app/divenav}
SHARED=${SHARED:-../shared/data}
SCRIPT_NAME=$(basename "$0")

# Stops the script when divenav is not built.
require_divenav() {
  if [ ! -x "$DIVENAV" ]; then
    echo "$SCRIPT_NAME: $DIVENAV not built (./run.sh build first)" >&2
    exit 1
  fi
}

# Stops the script when there is no X server (the window's figures need one).
require_display() {
  local screen=${1:-1280x1024x24}
  if [ -z "${DISPLAY:-}" ]; then
    echo "$SCRIPT_NAME: no X server; run it under xvfb-run -a -s \"-screen 0 $screen\"" >&2
    exit 1
  fi
}

# shared_present DIR [WHAT]: true when DIR (real data from ../shared) exists; otherwise says so on
# stderr and is false, so that the caller decides: `shared_present "$SHARED/xio" || exit 0`.
shared_present() {
  [ -d "$1" ] && return 0
  echo "$SCRIPT_NAME: $1 not present (a plain clone has no shared data)${2:+; $2}" >&2
  return 1
}

# long_dive DIR: the 2-hour, 100 Hz phone-grade dive (seed 11; docs/benchmarks.md, "Whole
# process", and docs/benchmarks-ui.md) simulated into DIR/log.csv and processed into
# DIR/track.csv, once: a DIR that holds its track already is reused.
long_dive() {
  local dir=$1
  mkdir -p "$dir"
  [ -f "$dir/track.csv" ] && return 0
  "$DIVENAV" simulate --scenario dive --seed 11 --grade phone --rate 100 --duration 7200 \
    --out "$dir" >/dev/null
  "$DIVENAV" process "$dir/log.csv" --out "$dir" --quiet
}
