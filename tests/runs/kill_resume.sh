#!/usr/bin/env bash
# A run killed with SIGKILL and then resumed ends with the same history.csv
# as an uninterrupted run (same thread count).
set -u
debond=$1; root=$2
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
scenario="$root/tests/runs/microbond-coarse.toml"
"$debond" --threads 1 run "$scenario" -o "$tmp/straight" > /dev/null 2>&1 || { echo "straight run failed"; exit 1; }
"$debond" --threads 1 run "$scenario" -o "$tmp/killed" > /dev/null 2>&1 &
pid=$!
# Wait for the second checkpoint, then kill without warning.
for _ in $(seq 1 600); do
  [ -f "$tmp/killed/checkpoint.dbw" ] && [ "$(wc -l < "$tmp/killed/history.csv" 2>/dev/null || echo 0)" -gt 40 ] && break
  sleep 0.05
done
kill -9 "$pid" 2> /dev/null; wait "$pid" 2> /dev/null
[ -f "$tmp/killed/summary.json" ] && { echo "the run finished before it could be killed; nothing tested"; exit 1; }
[ -f "$tmp/killed/checkpoint.dbw" ] || { echo "no checkpoint written"; exit 1; }
"$debond" --threads 1 resume "$tmp/killed" > /dev/null 2>&1 || { echo "resume failed"; exit 1; }
if cmp -s "$tmp/straight/history.csv" "$tmp/killed/history.csv"; then
  echo "history.csv identical after kill -9 and resume ($(wc -l < "$tmp/straight/history.csv") lines)"
else
  echo "history.csv differs"; diff "$tmp/straight/history.csv" "$tmp/killed/history.csv" | head -5; exit 1
fi
