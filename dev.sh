#!/usr/bin/env bash
# HomingLab developer entry point.
#   ./dev.sh run    install what is missing, build, open the GUI on datasets/lab-stereo
#                   (no display: run the batch evaluation of that dataset and print it)
#   ./dev.sh test   install what is missing, build, run the whole test suite (ctest; label `full`,
#                   the 15-minute README-figures tier, only when asked: ./dev.sh test -L full)
#   ./dev.sh build  install what is missing and build only
#   ./dev.sh sanitize  build everything (GUI too) with ASan + UBSan in build-asan and run its tests
#   ./dev.sh fuzz [S]  build the libFuzzer targets with clang in build-fuzz and run each S seconds (default 20)
#   ./dev.sh package   a Release build without tests in build-package, then its Debian packages
#                      (hominglab_*.deb, hominglab-dev_*.deb: cmake/Packaging.cmake)
# Safe to run repeatedly: apt runs only when a package is missing.
# HOMINGLAB_DEBUG_INFO=lines builds with line tables only (-g1: faster to compile; CI uses it).
# HOMINGLAB_UNITY_BUILD=ON compiles sources in batches (a clean build in half the time; CI uses it).
set -euo pipefail
cd "$(dirname "$0")"

PACKAGES=(
  build-essential cmake ninja-build pkg-config git
  qt6-base-dev libqt6opengl6-dev libgl-dev qt6-svg-dev
  libopencv-dev libeigen3-dev libvtk9-dev libpng-dev libjpeg-dev libtbb-dev
  libgtest-dev libgmock-dev libbenchmark-dev desktop-file-utils
  libsqlite3-dev libyaml-cpp-dev libcli11-dev nlohmann-json3-dev
  xvfb xauth libgl1-mesa-dri python3 python3-dev pybind11-dev python3-numpy python3-pytest
  clang libclang-rt-14-dev lld
)

install_missing() {
  local missing=()
  for p in "${PACKAGES[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  [ ${#missing[@]} -eq 0 ] && return 0
  echo "dev.sh: installing ${missing[*]}" >&2
  local sudo=""
  [ "$(id -u)" -ne 0 ] && sudo="sudo"
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
}

BUILD_DIR=${BUILD_DIR:-build}
JOBS=${JOBS:-$(nproc)}

build() {
  local werror=OFF
  [ "${CI:-}" = "true" ] && werror=ON
  cmake -S . -B "$BUILD_DIR" -G Ninja -DCMAKE_BUILD_TYPE=${BUILD_TYPE:-RelWithDebInfo} \
    -DHOMINGLAB_WERROR=${HOMINGLAB_WERROR:-$werror} -DHOMINGLAB_DEBUG_INFO=${HOMINGLAB_DEBUG_INFO:-full} \
    -DHOMINGLAB_UNITY_BUILD=${HOMINGLAB_UNITY_BUILD:-OFF} >/dev/null
  cmake --build "$BUILD_DIR" -j "$JOBS"
}

# ctest with the given arguments. With HOMINGLAB_NO_SKIPS=1 (CI) a skipped or not-run test
# fails the run: each GoogleTest program already fails on a skip (tests/testing/test_main.cpp),
# this catches the script tests and programs ctest could not start.
ctest_no_skips() {
  local log; log=$(mktemp)
  local rc=0
  ctest "$@" 2>&1 | tee "$log" || rc=$?
  if [ "${HOMINGLAB_NO_SKIPS:-}" = "1" ] && grep -Eq '\*\*\*(Skipped|Not Run)' "$log"; then
    echo "dev.sh: tests were skipped or not run, and HOMINGLAB_NO_SKIPS=1 allows none:" >&2
    grep -E '\*\*\*(Skipped|Not Run)' "$log" >&2
    rc=1
  fi
  rm -f "$log"
  return "$rc"
}

run_tests() {
  # GUI tests register themselves under xvfb-run or with QT_QPA_PLATFORM=offscreen. Timeouts
  # are each test's own (cmake/HomingLab.cmake). Without arguments every test but label
  # `full` (the whole slow tier of the README figures, 15 minutes: ./dev.sh test -L full).
  [ $# -eq 0 ] && set -- -LE full
  ctest_no_skips --test-dir "$BUILD_DIR" --output-on-failure -j "$JOBS" "$@"
}

sanitize() {
  local dir=build-asan
  # No Python module here: an instrumented module cannot load into Debian's uninstrumented python3.
  cmake -S . -B "$dir" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DHOMINGLAB_SANITIZE=ON -DHOMINGLAB_BUILD_GUI=ON \
    -DHOMINGLAB_BUILD_PYTHON=OFF \
    -DHOMINGLAB_BUILD_BENCHMARKS=OFF -DHOMINGLAB_WERROR=OFF -DHOMINGLAB_DEBUG_INFO=lines \
    -DHOMINGLAB_UNITY_BUILD=${HOMINGLAB_UNITY_BUILD:-OFF} >/dev/null
  cmake --build "$dir" -j "$JOBS"
  # Leaks inside Qt, Mesa and fontconfig are suppressed by tests/sanitizer/lsan.supp (the
  # GUI programs run here too); timeouts are tripled by cmake/HomingLab.cmake.
  export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1
  export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
  export LSAN_OPTIONS=suppressions=$PWD/tests/sanitizer/lsan.supp:print_suppressions=0
  local junit=$PWD/$dir/sanitize-junit.xml rc=0
  ctest_no_skips --test-dir "$dir" --output-on-failure -j "$JOBS" -LE slow --output-junit "$junit" || rc=$?
  [ "$rc" -eq 0 ] && return 0
  # Only LeakSanitizer's own exit-time crash ("Tracer caught signal 11" after every test of
  # the program had passed, seen on 2 busy cores) is retried, once; any other failure fails.
  local retry
  retry=$(python3 tests/sanitizer/tracer_crashes.py "$junit") || return 1
  [ -n "$retry" ] || return "$rc"
  echo "dev.sh: LeakSanitizer's tracer crashed at exit in: $retry; running those once more" >&2
  ctest_no_skips --test-dir "$dir" --output-on-failure -R "^($(echo "$retry" | paste -sd'|'))\$"
}

package() {
  local dir=build-package
  cmake -S . -B "$dir" -G Ninja -DCMAKE_BUILD_TYPE=Release -DBUILD_TESTING=OFF -DCMAKE_INSTALL_PREFIX=/usr \
    -DHOMINGLAB_UNITY_BUILD=${HOMINGLAB_UNITY_BUILD:-ON} >/dev/null
  cmake --build "$dir" -j "$JOBS"
  (cd "$dir" && cpack)
  echo "dev.sh: install with: sudo apt install $(ls "$PWD/$dir"/hominglab_*.deb) (and hominglab-dev_*.deb to build against it)" >&2
}

run_app() {
  local data=datasets/lab-stereo
  if [ -n "${DISPLAY:-}${WAYLAND_DISPLAY:-}" ] && [ -x "$BUILD_DIR/app/gui/hominglab" ]; then
    exec "$BUILD_DIR/app/gui/hominglab" "$data"
  fi
  echo "dev.sh: no display; describing $data with the batch tool instead of opening the GUI" >&2
  "$BUILD_DIR/app/cli/hominglab-cli" info "$data" --table
  echo; echo "dev.sh: every homing method from cell g_0_0 to the home, against ground truth" >&2
  "$BUILD_DIR/app/cli/hominglab-cli" home "$data" --home home --current g_0_0 --method all --preset table-4.1
  echo; echo "dev.sh: the vector field of every method over the grid (AAE, return ratio)" >&2
  local out; out=$(mktemp -d)
  "$BUILD_DIR/app/cli/hominglab-cli" field "$data" --home home --method all --preset table-4.1 --quiet \
    --out "$out/field.csv"
  rm -rf "$out"
}

case "${1:-}" in
  deps) install_missing ;;
  build) install_missing; build ;;
  run) install_missing; build; run_app ;;
  test) shift; install_missing; build; run_tests "$@" ;;
  sanitize) install_missing; sanitize ;;
  fuzz) install_missing; tests/fuzz/run_fuzzers.sh "${2:-20}" ;;
  package) install_missing; package ;;
  *) echo "usage: ./dev.sh run|test|build|sanitize|fuzz|package" >&2; exit 2 ;;
esac
