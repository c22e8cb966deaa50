#!/usr/bin/env bash
# Regenerates the bundled sample datasets. Usage:
#   datasets/regenerate.sh [PATH/TO/hominglab-cli] [OUTPUT_ROOT]
# Defaults: build/app/cli/hominglab-cli and datasets/. The test samples_regenerate_bytes_match
# runs this into a temporary folder and compares every byte with the committed samples.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
cli=${1:-$here/../build/app/cli/hominglab-cli}
out=${2:-$here}

# Stereo strips with depth over a 3 x 3 grid at 1 m in `lab`, plus the home rolled 20 degrees.
"$cli" simulate --world lab --views strip --strip-size 160x120 --grid 3x3 --spacing 1.0 \
  --home home=0,0,0 --home home-rolled=0,0,0,20,0 --seed 1 --name lab-stereo \
  --out "$out/lab-stereo" --force --quiet

# Grey panoramas (no depth) over the 10 x 17 grid at 0.3 m of `room-grid`, Bielefeld-style.
"$cli" simulate --world room-grid --views pano --pano-size 288x60 --grey --no-depth --seed 1 \
  --name room-panorama --out "$out/room-panorama" --force --quiet
