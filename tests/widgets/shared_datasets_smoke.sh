#!/usr/bin/env bash
# The GUI opens every real recording in ../shared/datasets and shows its first snapshot
# (a screenshot run exits 0 only once images are on screen, 1 on any reported error).
# Skips when the folder is absent, fails then if HOMINGLAB_REQUIRE_SHARED_DATA=1 (CI).
# usage: shared_datasets_smoke.sh HOMINGLAB SOURCE_ROOT
set -uo pipefail
gui=$1
shared=$2/../shared/datasets
if [ ! -d "$shared" ]; then
  if [ "${HOMINGLAB_REQUIRE_SHARED_DATA:-}" = "1" ]; then echo "missing $shared"; exit 1; fi
  echo "skipped: $shared is absent"; exit 77  # ctest: Skipped (SKIP_RETURN_CODE)
fi
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
status=0
check() {
  local name=$1; shift
  if "$gui" "$shared/$name" --screenshot "$tmp/$name.png" "$@" 2>"$tmp/$name.err" && [ -s "$tmp/$name.png" ]; then
    echo "ok: $name"
  else
    echo "FAILED: $name: $(cat "$tmp/$name.err")"; status=1
  fi
}
check bob-example_grid
check bob-example_route
check rgbd-office-5
check kitti-stereo-pair --intrinsics 718.856,718.856,607.1928,185.2157 --baseline 0.573
exit $status
