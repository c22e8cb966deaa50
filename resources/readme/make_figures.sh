#!/usr/bin/env bash
# Regenerates the README figures: a rendered strip and panorama, a match drawing, the GUI screenshot,
# a vector field and a playback track.
#   resources/readme/make_figures.sh [BUILD_DIR]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$here/../..
build=${1:-$root/build}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
"$build/app/cli/hominglab-cli" simulate --world lab --views strip,pano --pose view=0.5,-0.3,20 \
  --out "$tmp/fig" --quiet
cp "$tmp/fig/view_strip.png" "$here/strip-5x320x240.png"
cp "$tmp/fig/view_pano.png" "$here/panorama-720x150.png"
xvfb-run -a -s "-screen 0 1600x1000x24" "$build/app/gui/hominglab" "$root/datasets/lab-stereo" \
  --select home-rolled --screenshot "$here/gui.png"
# One screenshot per panel, as the workbench test saves them (3D view: the xvfb test).
HOMINGLAB_SOURCE_ROOT=$root HOMINGLAB_SCREENSHOT_DIR=$tmp/panels QT_QPA_PLATFORM=offscreen \
  "$build/tests/widgets/gui_workbench_test" --gtest_filter='*LabStereo*:*FieldDraws*:*PlaybackSteps*' >/dev/null
HOMINGLAB_SOURCE_ROOT=$root HOMINGLAB_SCREENSHOT_DIR=$tmp/panels xvfb-run -a -s "-screen 0 1280x1024x24" \
  "$build/tests/widgets/widgets_view3d_test" >/dev/null
for panel in correspondences results dataset options map-field map-playback playback view3d image-difference; do
  cp "$tmp/panels/$panel.png" "$here/gui-$panel.png"
done
"$build/app/cli/hominglab-cli" match "$root/datasets/lab-stereo" --home home-rolled --current g_0_0 --no-cache \
  --draw "$here/matches-lab.png" >/dev/null
"$build/app/cli/hominglab-cli" field "$root/datasets/room-panorama" --home g_0_0 --method alv --no-cache --quiet \
  --out "$tmp/field.csv" --plot "$tmp/field.svg" >/dev/null
cp "$tmp/field.png" "$here/field-room-alv-corner.png"
"$build/app/cli/hominglab-cli" experiment rhsv-clutter --quiet --out "$tmp/clutter" >/dev/null
cp "$tmp/clutter/rhsv-clutter-tracks-rhsv-body.svg" "$here/playback-clutter-rhsv.svg"
"$build/app/cli/hominglab-cli" experiment rhsv-tilt --quiet --out "$tmp/tilt" >/dev/null
cp "$tmp/tilt/rhsv-tilt-errors.svg" "$here/rhsv-tilt-errors.svg"
