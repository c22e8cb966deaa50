#!/usr/bin/env bash
# HomingLab developer entry point.
#   ./dev.sh run    install what is missing, build, open the GUI on datasets/lab-stereo
#                   (no display: run the batch evaluation of that dataset and print it)
#   ./dev.sh test   install what is missing, build, run the whole test suite (ctest)
#   ./dev.sh build  install what is missing and build only
#   ./dev.sh sanitize  build the core and CLI with ASan + UBSan in build-asan and run their tests
#   ./dev.sh fuzz [S]  build the libFuzzer targets with clang in build-fuzz and run each S seconds (default 20)
# Safe to run repeatedly: apt runs only when a package is missing.
# HOMINGLAB_DEBUG_INFO=lines builds with line tables only (-g1: faster to compile; CI uses it).
# HOMINGLAB_UNITY_BUILD=ON compiles sources in batches (a clean build in half the time; CI uses it).
set -euo pipefail
cd "$(dirname "$0")"

PACKAGES=(
  build-essential cmake ninja-build pkg-config git
  qt6-base-dev libqt6opengl6-dev libgl-dev qt6-svg-dev
  libopencv-dev libeigen3-dev libvtk9-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libsqlite3-dev libyaml-cpp-dev libcli11-dev nlohmann-json3-dev
  xvfb xauth libgl1-mesa-dri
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

run_tests() {
  # GUI tests register themselves under xvfb-run or with QT_QPA_PLATFORM=offscreen.
  ctest --test-dir "$BUILD_DIR" --output-on-failure -j "$JOBS" --timeout 900 "$@"
}

sanitize() {
  local dir=build-asan
  cmake -S . -B "$dir" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DHOMINGLAB_SANITIZE=ON -DHOMINGLAB_BUILD_GUI=OFF \
    -DHOMINGLAB_BUILD_BENCHMARKS=OFF -DHOMINGLAB_WERROR=OFF -DHOMINGLAB_DEBUG_INFO=lines \
    -DHOMINGLAB_UNITY_BUILD=${HOMINGLAB_UNITY_BUILD:-OFF} >/dev/null
  cmake --build "$dir" -j "$JOBS"
  # A failed program runs once more: LeakSanitizer's exit-time tracer can crash under load
  # ("Tracer caught signal 11" after all of features_match_test's tests had passed, once, on
  # 2 busy cores). A real failure fails twice, and the first run's output stays in the log.
  ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
    ctest --test-dir "$dir" --output-on-failure -j "$JOBS" --timeout 1800 -LE slow --repeat until-pass:2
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
  *) echo "usage: ./dev.sh run|test|build|sanitize|fuzz" >&2; exit 2 ;;
esac
