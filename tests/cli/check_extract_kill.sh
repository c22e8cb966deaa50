#!/usr/bin/env bash
# kill -9 during `extract` leaves a valid cache, and so does Ctrl-C (exit 130): the rerun
# resumes (hits > 0, misses > 0) and its features are bit-identical to a run without cache
# (--digest, computed with another thread count), as are those of a fully cached run.
# Usage: check_extract_kill.sh HOMINGLAB_CLI SOURCE_ROOT
set -u
cli=$1
ds=$2/datasets/room-panorama
tmp=$(mktemp -d)
trap 'kill -9 "${pid:-}" 2>/dev/null; rm -rf "$tmp"' EXIT
opts=(--features sift-upright --max-features 300)
fail() { echo "FAIL: $*"; for f in "$tmp"/*.out "$tmp"/*.err; do echo "--- $f"; tr '\r' '\n' <"$f" | tail -5; done; exit 1; }
field() { sed -n "s/^$1: //p" "$2"; }

# Starts a one-thread run (so the signal lands well inside it), waits until its progress line
# shows at least $2 snapshots done, sends signal $1; sets done_count and rc.
interrupt() {
  "$cli" extract "$ds" "${opts[@]}" --threads 1 --cache "$tmp/c.sqlite" >"$tmp/$3.out" 2>"$tmp/$3.err" &
  pid=$!
  done_count=0
  for _ in $(seq 1 1000); do
    done_count=$(tr '\r' '\n' <"$tmp/$3.err" | sed -n 's/.*[ (]\([0-9]*\)\/[0-9]* snapshots.*/\1/p' | tail -1)
    [ "${done_count:-0}" -ge "$2" ] && break
    kill -0 "$pid" 2>/dev/null || break
    sleep 0.02
  done
  kill "-$1" "$pid" 2>/dev/null
  wait "$pid" 2>/dev/null
  rc=$?
  [ "${done_count:-0}" -ge "$2" ] || fail "$3 run reported no progress before the signal"
}

interrupt KILL 10 killed
[ "$rc" -eq 137 ] || fail "expected the first run to die of SIGKILL (137), got $rc"
killed_at=$done_count
interrupt INT $((done_count + 10)) interrupted
[ "$rc" -eq 130 ] || fail "expected exit 130 after SIGINT, got $rc"
grep -q interrupted "$tmp/interrupted.err" || fail "no 'interrupted' message after SIGINT"

"$cli" extract "$ds" "${opts[@]}" --cache "$tmp/c.sqlite" --digest --quiet --threads 2 >"$tmp/resumed.out" 2>"$tmp/resumed.err" ||
  fail "resumed run failed"
"$cli" extract "$ds" "${opts[@]}" --no-cache --digest --quiet --threads 1 >"$tmp/fresh.out" 2>"$tmp/fresh.err" ||
  fail "run without cache failed"
"$cli" extract "$ds" "${opts[@]}" --cache "$tmp/c.sqlite" --digest --quiet --threads 2 >"$tmp/cached.out" \
  2>"$tmp/cached.err" || fail "fully cached run failed"

views=$(field views "$tmp/fresh.out")
hits=$(field hits "$tmp/resumed.out")
misses=$(field misses "$tmp/resumed.out")
[ "$views" -gt 100 ] || fail "expected over 100 views, got '$views'"
[ "$hits" -ge "$done_count" ] || fail "resumed run: $hits hits, but $done_count views were done before the kill"
[ "$misses" -gt 0 ] || fail "resumed run had no misses: the kill came after the end"
[ $((hits + misses)) -eq "$views" ] || fail "resumed run: hits $hits + misses $misses != views $views"
[ "$(field hits "$tmp/cached.out")" -eq "$views" ] || fail "fully cached run did not hit every view"
[ "$(field misses "$tmp/fresh.out")" -eq "$views" ] || fail "run without cache did not compute every view"
d_resumed=$(field digest "$tmp/resumed.out")
d_fresh=$(field digest "$tmp/fresh.out")
d_cached=$(field digest "$tmp/cached.out")
[ -n "$d_fresh" ] || fail "no digest printed"
[ "$d_resumed" = "$d_fresh" ] || fail "digest after kill and resume $d_resumed != without cache $d_fresh"
[ "$d_cached" = "$d_fresh" ] || fail "digest of the cached run $d_cached != without cache $d_fresh"
[ "$(field features "$tmp/resumed.out")" = "$(field features "$tmp/fresh.out")" ] || fail "feature totals differ"
echo "ok: killed after $killed_at snapshots, interrupted after $done_count; resumed with $hits hits, $misses misses; digest $d_fresh"
