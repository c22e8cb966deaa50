#!/usr/bin/env bash
# Writes the outputs a refactor must not change into OUT: the bundled samples' field tables and
# JSON for every method, `home` on a sample pair, a playback, and small runs of each paper
# experiment. Timings are zeroed or dropped, so two builds of the same behaviour give
# byte-identical folders:
#   tests/golden/outputs.sh build-old/app/cli/hominglab-cli /tmp/old
#   tests/golden/outputs.sh build/app/cli/hominglab-cli /tmp/new && diff -r /tmp/old /tmp/new
set -euo pipefail
cli=$(realpath "$1")
out=$2
root=$(cd "$(dirname "$0")/../.." && pwd)
mkdir -p "$out"
out=$(realpath "$out")
for spec in lab-stereo:home room-panorama:g_4_8; do
  name=${spec%%:*} home=${spec#*:}
  data=$root/datasets/$name
  "$cli" field "$data" --home "$home" --method all --preset table-4.1 --no-cache --threads 2 --quiet \
    --out "$out/field-$name.csv" >/dev/null 2>&1
  "$cli" field "$data" --home "$home" --method all --preset table-4.1 --no-cache --threads 2 --json \
    --out "$out/stdout-run.csv" 2>/dev/null >"$out/field-$name.json"
  rm -f "$out/stdout-run.csv" "$out/stdout-run.json"
done
"$cli" home "$root/datasets/lab-stereo" --home home --current g_0_0 --method all --preset table-4.1 \
  --no-cache --json >"$out/home-lab-stereo.json"
"$cli" playback --world lab --home 0,0,0 --start 1.5,0.8,30 --method hsv --max-steps 12 --no-cache \
  --out "$out/playback-hsv" >/dev/null
"$cli" playback --world lab --home 0,0,0,10 --start 1.5,0.8,30 --method rhsv --max-steps 12 \
  --no-cache --out "$out/playback-rhsv" >/dev/null
"$cli" experiment bon-fields --trials 3 --predsearch-trials 1 --grid-step 1 --no-timings --threads 2 \
  --out "$out/bon-fields" >/dev/null
"$cli" experiment rhsv-tilt --trials 1 --starts axis --max-steps 8 --threads 2 --out "$out/rhsv-tilt" >/dev/null
"$cli" experiment rhsv-clutter --trials 1 --max-steps 8 --threads 2 --out "$out/rhsv-clutter" >/dev/null
"$cli" experiment omni-structure --trials 1 --max-steps 8 --threads 2 --out "$out/omni-structure" >/dev/null
/usr/bin/python3 "$root/tests/golden/scrub.py" "$root" "$out"
echo "golden outputs: $(find "$out" -type f | wc -l) files in $out"
