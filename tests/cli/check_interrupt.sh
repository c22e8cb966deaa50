#!/usr/bin/env bash
# Sends SIGINT to a running simulate and checks: exit code 130, no dataset, no partial folder.
set -u
cli=$1
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
"$cli" simulate --world lab --grid 20x20 --spacing 0.1 --views strip --strip-size 160x120 --out "$tmp/ds" 2>"$tmp/err" &
pid=$!
# Wait until it has started writing, then interrupt.
for _ in $(seq 1 200); do
  ls -A "$tmp" | grep -q partial && break
  sleep 0.05
done
kill -INT "$pid"
wait "$pid"
rc=$?
if [ "$rc" -ne 130 ]; then echo "expected exit 130, got $rc"; cat "$tmp/err"; exit 1; fi
if [ -e "$tmp/ds" ]; then echo "interrupted simulate left $tmp/ds"; exit 1; fi
if ls -A "$tmp" | grep -q partial; then echo "interrupted simulate left a partial folder"; ls -A "$tmp"; exit 1; fi
grep -q "interrupted" "$tmp/err" || { echo "no 'interrupted' message"; cat "$tmp/err"; exit 1; }
echo "ok: exit 130, nothing left behind"
