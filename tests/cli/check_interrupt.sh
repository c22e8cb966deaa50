#!/usr/bin/env bash
# Interrupts a running simulate with each catchable terminating signal and checks: exit code
# 128 + the signal's number (130 for SIGINT), no dataset, no partial folder. Then kill -9,
# which cannot be caught, leaves a partial folder: the next run removes it and says so.
set -u
cli=$1
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

start() {
  "$cli" simulate --world lab --grid 20x20 --spacing 0.1 --views strip --strip-size 160x120 --out "$tmp/ds" 2>"$tmp/err" &
  pid=$!
  # Wait until it has started writing.
  for _ in $(seq 1 200); do
    ls -A "$tmp" | grep -q partial && return
    sleep 0.05
  done
}

for sig in INT TERM HUP QUIT; do
  start
  kill -"$sig" "$pid"
  wait "$pid"
  rc=$?
  want=$((128 + $(kill -l "$sig")))
  if [ "$rc" -ne "$want" ]; then echo "SIG$sig: expected exit $want, got $rc"; cat "$tmp/err"; exit 1; fi
  if [ -e "$tmp/ds" ]; then echo "SIG$sig: interrupted simulate left $tmp/ds"; exit 1; fi
  if ls -A "$tmp" | grep -q partial; then echo "SIG$sig: left a partial folder"; ls -A "$tmp"; exit 1; fi
  grep -q "interrupted" "$tmp/err" || { echo "SIG$sig: no 'interrupted' message"; cat "$tmp/err"; exit 1; }
  echo "ok: SIG$sig exits $rc, nothing left behind"
done

start
kill -KILL "$pid"
wait "$pid"
left=$(ls -A "$tmp" | grep partial)
[ -n "$left" ] || { echo "kill -9 left no partial folder: the test no longer tests the clean-up"; exit 1; }
"$cli" simulate --world lab --grid 2x2 --spacing 0.1 --views strip --strip-size 160x120 --out "$tmp/ds" >/dev/null 2>"$tmp/err" || {
  cat "$tmp/err"; exit 1; }
if ls -A "$tmp" | grep -q partial; then echo "the next run kept $left"; exit 1; fi
grep -q "removed $tmp/$left, left by an interrupted run" "$tmp/err" || { echo "no message about $left"; cat "$tmp/err"; exit 1; }
echo "ok: kill -9 debris $left removed by the next run"

# A second signal while the first is honoured exits at once. Both are delivered together
# (the process is stopped while they are sent), so the second always finds the first at work.
rm -rf "$tmp/ds"
start
kill -STOP "$pid"
kill -INT "$pid"
kill -TERM "$pid"
kill -CONT "$pid"
wait "$pid"
rc=$?
if [ "$rc" -ne 130 ] && [ "$rc" -ne 143 ]; then echo "two signals: expected exit 130 or 143, got $rc"; cat "$tmp/err"; exit 1; fi
grep -q "interrupted again, exiting now" "$tmp/err" || { echo "two signals: no 'interrupted again' message"; cat "$tmp/err"; exit 1; }
[ -e "$tmp/ds" ] && { echo "two signals: left a dataset"; exit 1; }
echo "ok: a second signal exits at once ($rc)"
