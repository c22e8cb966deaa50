#!/usr/bin/env bash
# Regenerates the bundled samples with datasets/regenerate.sh and compares every byte.
set -eu
cli=$1
root=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
bash "$root/datasets/regenerate.sh" "$cli" "$tmp" >/dev/null
status=0
for name in lab-stereo room-panorama; do
  if ! diff -rq "$root/datasets/$name" "$tmp/$name"; then
    echo "datasets/$name differs from its regeneration"
    status=1
  else
    echo "datasets/$name: $(ls "$tmp/$name" | wc -l) files identical"
  fi
done
exit $status
