#!/usr/bin/env bash
# DiveNav's one entry point for people and CI:
#   ./run.sh demo    install what is missing, build, open the window on the demo dive
#                    (headless simulate + process when there is no display)
#   ./run.sh test    install what is missing, build, run the whole test suite
#   ./run.sh build   install what is missing and build only
#   ./run.sh sanitize          the whole suite under ASan + UBSan in build-sanitize/
#                              (DIVENAV_SANITIZE_UI=OFF: without the window and its tests)
#   ./run.sh fuzz [SECONDS]    builds the libFuzzer targets (clang, the readers only) in
#                              build-fuzz/ and runs each SECONDS (default 60) on
#                              tests/fuzz/corpus/; fails on any crash, leak or timeout
#                              (DIVENAV_FUZZ_PREBUILT=1: run the targets built before, no build)
set -euo pipefail
cd "$(dirname "$0")"
ROOT=$(pwd)
BUILD_DIR=${DIVENAV_BUILD_DIR:-$ROOT/build}

install_missing_packages() {
  local wanted missing=()
  mapfile -t wanted < <(grep -v '^#' packaging/build-depends.txt | grep -v '^$')
  for package in "${wanted[@]}"; do
    dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed" \
      || missing+=("$package")
  done
  [ ${#missing[@]} -eq 0 ] && return 0
  local sudo=""
  [ "$(id -u)" -ne 0 ] && sudo="sudo"
  echo "run.sh: installing Debian packages: ${missing[*]}"
  $sudo apt-get update -q
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -q --no-install-recommends "${missing[@]}"
}

build() {
  install_missing_packages
  local launcher=()
  if command -v ccache >/dev/null; then
    launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
    # Paths relative to the clone, so another clone of the repository hits the same cache.
    export CCACHE_BASEDIR="$ROOT"
  fi
  cmake -S "$ROOT" -B "$BUILD_DIR" -G Ninja -DCMAKE_BUILD_TYPE=Release "${launcher[@]}" >/dev/null
  cmake --build "$BUILD_DIR"
}

demo() {
  build
  if [ -n "${DISPLAY:-}${WAYLAND_DISPLAY:-}" ] && [ -z "${DIVENAV_HEADLESS:-}" ]; then
    # The window opens on the embedded demo dive (simulated and reconstructed at first start).
    exec "$BUILD_DIR/app/divenav"
  fi
  echo "run.sh: no display: running the demo headless (set DISPLAY to open the window)"
  local out="$ROOT/out/demo"
  mkdir -p "$out"
  "$BUILD_DIR/app/divenav" simulate --scenario dive --seed 1 --grade mems-good --out "$out"
  "$BUILD_DIR/app/divenav" process "$out/log.csv" --out "$out"
  echo "run.sh: demo dive reconstructed: $out/track.csv, $out/summary.json (truth: $out/truth.csv)"
}

run_tests() {
  build
  # One virtual X server for the whole run: the window's tests draw with OpenGL (VTK is GLX-only).
  xvfb-run -a -s "-screen 0 1280x1024x24" ctest --test-dir "$BUILD_DIR" --output-on-failure -j 2
}

# ASan + UBSan: any report aborts the process, so the test that ran it fails.
export_sanitizer_options() {
  export ASAN_OPTIONS="abort_on_error=1:detect_leaks=1:strict_string_checks=1:detect_stack_use_after_return=1"
  export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
}

sanitize() {
  install_missing_packages
  local dir="$ROOT/build-sanitize" launcher=()
  if command -v ccache >/dev/null; then
    launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
    export CCACHE_BASEDIR="$ROOT"
  fi
  cmake -S "$ROOT" -B "$dir" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DDIVENAV_SANITIZE=ON \
    -DDIVENAV_BUILD_BENCHMARKS=OFF -DDIVENAV_BUILD_UI="${DIVENAV_SANITIZE_UI:-ON}" \
    "${launcher[@]}" >/dev/null
  cmake --build "$dir"
  export_sanitizer_options
  # The package test runs cpack on this build: not what sanitizers are for, and slow.
  local status=0
  xvfb-run -a -s "-screen 0 1280x1024x24" \
    ctest --test-dir "$dir" --output-on-failure -j 2 -LE ui -E package-installs-and-runs || status=1
  # The window's tests without strict_string_checks: that check reads the whole source of every
  # strndup(s, n), and libxkbcommon-x11 (called by Qt's xcb plugin before any DiveNav code runs)
  # hands strndup a buffer of exactly n bytes with no NUL after it, which is legal C. With the
  # check on, all of them abort in QXcbConnection; every other check stays on. System libraries'
  # allocations kept until exit are suppressed by name in tests/sanitizers/lsan_ui.supp.
  # Libraries stay loaded (tests/sanitizers/keep_libraries_loaded.c); the preload comes before
  # the ASan runtime, hence verify_asan_link_order=0.
  local keep_loaded="$dir/keep_libraries_loaded.so"
  cc -shared -fPIC -O2 -o "$keep_loaded" "$ROOT/tests/sanitizers/keep_libraries_loaded.c"
  ASAN_OPTIONS="${ASAN_OPTIONS//strict_string_checks=1:/}:verify_asan_link_order=0" \
    LSAN_OPTIONS="suppressions=$ROOT/tests/sanitizers/lsan_ui.supp" LD_PRELOAD="$keep_loaded" \
    xvfb-run -a -s "-screen 0 1280x1024x24" \
    ctest --test-dir "$dir" --output-on-failure -j 2 -L ui || status=1
  return $status
}

fuzz() {
  install_missing_packages
  local seconds=${1:-60} dir="$ROOT/build-fuzz" launcher=()
  if command -v ccache >/dev/null; then
    launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
    export CCACHE_BASEDIR="$ROOT"
  fi
  local targets=()
  for source in "$ROOT"/tests/fuzz/fuzz_*.cpp; do
    targets+=("$(basename "$source" .cpp)")
  done
  # DIVENAV_FUZZ_PREBUILT=1: run the targets already in build-fuzz/ (a long run right after a
  # build, without configuring again).
  if [ -z "${DIVENAV_FUZZ_PREBUILT:-}" ]; then
    cmake -S "$ROOT" -B "$dir" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
      -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ -DDIVENAV_BUILD_FUZZERS=ON \
      -DDIVENAV_BUILD_UI=OFF -DDIVENAV_BUILD_TESTS=OFF -DDIVENAV_BUILD_BENCHMARKS=OFF \
      "${launcher[@]}" >/dev/null
    # Only the targets: the fuzz build's core and app targets would be a whole sanitized build.
    cmake --build "$dir" --target "${targets[@]}"
  fi
  export_sanitizer_options
  local failed=() log max_len
  for target in "${targets[@]}"; do
    local name=${target#fuzz_}
    # A reader's bugs show on small inputs; long ones only slow every execution down (the old
    # 64 KiB bound gave 3k executions/s). A recording's several CSV files need a little more.
    case "$name" in
      sensor_logger_*|phyphox_*) max_len=8192 ;;
      *) max_len=4096 ;;
    esac
    # The corpus grows in the build folder; the seeds in the repository are only read.
    mkdir -p "$dir/corpus/$name" "$dir/artifacts/$name"
    log="$dir/$target.log"
    echo "run.sh: fuzzing $name for $seconds s"
    if "$dir/tests/fuzz/$target" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
      -max_len="$max_len" -print_final_stats=1 -artifact_prefix="$dir/artifacts/$name/" \
      "$dir/corpus/$name" "$ROOT/tests/fuzz/corpus/$name" >"$log" 2>&1; then
      grep -E "stat::number_of_executed_units|stat::average_exec_per_sec|stat::peak_rss_mb" "$log" |
        sed "s/^/  $name: /"
    else
      failed+=("$name")
      tail -40 "$log" >&2
    fi
  done
  if [ ${#failed[@]} -gt 0 ]; then
    echo "run.sh: fuzz: crashes, leaks or timeouts in: ${failed[*]} (inputs in $dir/artifacts/)" >&2
    exit 1
  fi
  echo "run.sh: fuzz: no crash, leak or timeout in ${targets[*]}"
}

case "${1:-}" in
  demo) demo ;;
  test) run_tests ;;
  build) build ;;
  sanitize) sanitize ;;
  fuzz) fuzz "${2:-60}" ;;
  *) echo "usage: ./run.sh demo|test|build|sanitize|fuzz [SECONDS]" >&2; exit 2 ;;
esac
