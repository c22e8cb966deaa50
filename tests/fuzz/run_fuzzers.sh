#!/usr/bin/env bash
# Builds the libFuzzer targets with clang (in build-fuzz/, or $HOMINGLAB_FUZZ_BUILD) and runs
# each for SECONDS_PER_TARGET seconds (default 20) from its seed corpus in corpus/<target>/.
# Prints executions and crashes per target; exits 1 if any target crashed (the input is in
# <build>/crashes/). New interesting inputs go to <build>/corpus-work/, never into the tree.
#
#   tests/fuzz/run_fuzzers.sh 60
set -euo pipefail

seconds=${1:-20}
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
root=$(cd "$here/../.." && pwd)
build=${HOMINGLAB_FUZZ_BUILD:-$root/build-fuzz}
jobs=${HOMINGLAB_FUZZ_JOBS:-2}

cmake -S "$here" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ >"$build.configure.log" 2>&1 ||
  { cat "$build.configure.log"; exit 2; }
cmake --build "$build" -j "$jobs"

targets=(fuzz_csv fuzz_yaml fuzz_pose fuzz_tum fuzz_image_header fuzz_pattern)
mkdir -p "$build/crashes"
failed=0
printf '\n%-20s %12s %8s %8s\n' target executions crashes seeds
for t in "${targets[@]}"; do
  work="$build/corpus-work/$t"
  mkdir -p "$work"
  log="$build/$t.log"
  rm -f "$build/crashes/$t-"*
  set +e
  # The first folder receives new inputs; the seeds are only read. -rss_limit_mb guards
  # against inputs that make a parser allocate without bound.
  "$build/$t" -max_total_time="$seconds" -print_final_stats=1 -rss_limit_mb=2048 -timeout=10 \
    -artifact_prefix="$build/crashes/$t-" "$work" "$here/corpus/$t" >"$log" 2>&1
  rc=$?
  set -e
  execs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' || echo 0)
  crashes=$(find "$build/crashes" -name "$t-*" | wc -l)
  seeds=$(find "$here/corpus/$t" -type f | wc -l)
  printf '%-20s %12s %8s %8s\n' "$t" "${execs:-0}" "$crashes" "$seeds"
  if [ "$rc" -ne 0 ] || [ "$crashes" -ne 0 ]; then
    failed=1
    echo "  $t failed (exit $rc); log: $log" >&2
    grep -m1 -A12 -E 'ERROR: (AddressSanitizer|libFuzzer|UndefinedBehaviorSanitizer)|runtime error|uncaught exception' "$log" >&2 || tail -20 "$log" >&2
  fi
done
exit "$failed"
