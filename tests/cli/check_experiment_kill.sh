#!/usr/bin/env bash
# kill -9 during a trial-based experiment leaves its journal; rerunning the same command
# resumes (says how many trials were done) and writes the same trial table as a run that was
# never interrupted (measured *_ms columns aside), at another thread count.
# Usage: check_experiment_kill.sh HOMINGLAB_CLI
set -u
cli=$1
tmp=$(mktemp -d)
trap 'kill -9 "${pid:-}" 2>/dev/null; rm -rf "$tmp"' EXIT
opts=(omni-structure --trials 4 --view-size 240x50 --max-steps 12)
fail() { echo "FAIL: $*"; for f in "$tmp"/*.err; do echo "--- $f"; tr '\r' '\n' <"$f" | tail -5; done; exit 1; }
# The CSV without the columns whose header ends in _ms.
untimed() {
  awk -F, 'NR == 1 { for (i = 1; i <= NF; ++i) keep[i] = ($i !~ /_ms$/) }
           { line = ""; for (i = 1; i <= NF; ++i) if (keep[i]) line = line (line == "" ? "" : ",") $i; print line }' "$1"
}

"$cli" experiment "${opts[@]}" --threads 1 --out "$tmp/run" >"$tmp/killed.out" 2>"$tmp/killed.err" &
pid=$!
journal="$tmp/run/.omni-structure.journal"
for _ in $(seq 1 3000); do
  [ -f "$journal" ] && [ "$(grep -ac '^unit ' "$journal")" -ge 1 ] && break
  kill -0 "$pid" 2>/dev/null || break
  sleep 0.02
done
kill -9 "$pid" 2>/dev/null
wait "$pid" 2>/dev/null
rc=$?
[ "$rc" -eq 137 ] || fail "expected the run to die of SIGKILL (137), got $rc (did it finish before the kill?)"
[ -f "$journal" ] || fail "no journal after the kill"
[ ! -f "$tmp/run/omni-structure.csv" ] || fail "results written by a killed run"

"$cli" experiment "${opts[@]}" --threads 2 --out "$tmp/run" >"$tmp/resumed.out" 2>"$tmp/resumed.err" || fail "resumed run failed"
grep -q "resuming, [1-9][0-9]* of 8 units already done" "$tmp/resumed.err" || fail "the rerun did not resume"
[ ! -f "$journal" ] || fail "journal left after the finished run"
"$cli" experiment "${opts[@]}" --threads 1 --quiet --out "$tmp/fresh" >"$tmp/fresh.out" 2>"$tmp/fresh.err" || fail "fresh run failed"
[ "$(untimed "$tmp/run/omni-structure.csv")" = "$(untimed "$tmp/fresh/omni-structure.csv")" ] ||
  fail "resumed trial table differs from an uninterrupted run's"
[ "$(untimed "$tmp/fresh/omni-structure.csv" | wc -l)" -eq 9 ] || fail "expected a header and 8 trial rows"
echo "ok: killed after $(grep -o 'resuming, [0-9]*' "$tmp/resumed.err"), resumed table equals a fresh run's"
