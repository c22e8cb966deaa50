#!/usr/bin/env bash
# Smoke test of the `hominglab` executable, end to end:
#   --screenshot on a simulated dataset writes a PNG and exits 0;
#   a broken dataset exits 1 with the error on stderr (no dialog waits for a click);
#   bad arguments exit 2; --help works without a display.
# usage: screenshot_smoke.sh HOMINGLAB_CLI HOMINGLAB
set -euo pipefail
cli=$1
gui=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "screenshot_smoke: $*" >&2; exit 1; }

"$cli" simulate --world lab -o "$tmp/lab" --views strip,pano --strip-size 64x48 --pano-size 180x40 \
  --grid 2x1 --home 0,0,0 --threads 1 --supersample 1 -q

"$gui" "$tmp/lab" --select home --screenshot "$tmp/shot.png" || fail "screenshot run exited $?"
[ "$(head -c 4 "$tmp/shot.png" | od -An -c | tr -d ' ')" = "211PNG" ] || fail "no PNG written"

mkdir "$tmp/broken"
printf 'format: native\nviews: [ {{ not yaml\n' >"$tmp/broken/dataset.yaml"
rc=0
"$gui" "$tmp/broken" --screenshot "$tmp/broken.png" 2>"$tmp/stderr" || rc=$?
[ "$rc" -eq 1 ] || fail "broken dataset: exit $rc, expected 1"
grep -q "broken" "$tmp/stderr" || fail "broken dataset: error does not name the folder: $(cat "$tmp/stderr")"
[ ! -e "$tmp/broken.png" ] || fail "broken dataset: a screenshot was written anyway"

rc=0
"$gui" "$tmp/lab" --select no-such-id --screenshot "$tmp/x.png" 2>/dev/null || rc=$?
[ "$rc" -eq 1 ] || fail "unknown --select: exit $rc, expected 1"

rc=0
"$gui" --no-such-option 2>/dev/null || rc=$?
[ "$rc" -eq 2 ] || fail "bad option: exit $rc, expected 2"

env -u DISPLAY -u QT_QPA_PLATFORM "$gui" --help | grep -q -- "--screenshot" || fail "--help"
echo "screenshot_smoke: ok"
