#!/usr/bin/env bash
# `debond run -o`: an existing folder is refused before the specimen is
# built (the --force hint given because --force would help); a path under a
# file is refused without that hint; and history.csv never holds the same
# step twice, also when the last step is a record step; summary.json gives the
# stepping time apart from the wall time.
set -u
debond=$1; root=$2
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
scenario="$root/tests/runs/microbond-coarse.toml"
fail=0

mkdir "$tmp/exists"
"$debond" --threads 1 run "$scenario" -o "$tmp/exists" > "$tmp/out" 2> "$tmp/err"; rc=$?
if [ "$rc" -ne 2 ] || ! grep -q "already exists" "$tmp/err" || ! grep -q -- "--force" "$tmp/err"; then
  echo "existing -o: exit $rc, expected 2 with 'already exists' and the --force hint:"; cat "$tmp/err"; fail=1
fi
if grep -q "particles:" "$tmp/out"; then
  echo "existing -o: the specimen was built before the refusal:"; cat "$tmp/out"; fail=1
fi
[ -z "$(ls -A "$tmp/exists")" ] || { echo "existing -o: something was written into it"; fail=1; }

touch "$tmp/afile"
"$debond" --threads 1 run "$scenario" -o "$tmp/afile/run" > "$tmp/out" 2> "$tmp/err"; rc=$?
if [ "$rc" -ne 2 ] || ! grep -q "not a folder" "$tmp/err" || grep -q -- "--force" "$tmp/err"; then
  echo "-o under a file: exit $rc, expected 2, 'not a folder' and no --force hint:"; cat "$tmp/err"; fail=1
fi
grep -q "particles:" "$tmp/out" && { echo "-o under a file: the specimen was built first"; fail=1; }

# 600 steps recorded every 100: the last step is a record step.
"$debond" --threads 1 run "$scenario" -o "$tmp/steps" --set stop.steps=600 \
  --set output.record_every=100 > /dev/null 2> "$tmp/err" || { echo "short run failed"; cat "$tmp/err"; fail=1; }
dups=$(awk -F, 'NR > 2 && $2 == last { print $2 } { last = $2 }' "$tmp/steps/history.csv")
if [ -n "$dups" ]; then
  echo "history.csv repeats step(s): $dups"; fail=1
fi
rows=$(($(wc -l < "$tmp/steps/history.csv") - 1))
[ "$rows" -eq 7 ] || { echo "history.csv has $rows rows, expected 7 (step 0, then every 100 to 600)"; fail=1; }
# summary.json: the stepping time apart from the wall time, and the rate from it.
/usr/bin/python3 - "$tmp/steps/summary.json" <<'PY' || fail=1
import json, sys
s = json.load(open(sys.argv[1]))
p = s["performance"]
step, wall = p.get("stepping_time_s", -1), p["wall_time_s"]
rate = s["particles"] * s["steps"] / step if step > 0 else 0
if not (0 < step <= wall) or abs(p["particle_steps_per_s"] - rate) > 1e-6 * rate:
    sys.exit(f"performance: {p} (expected 0 < stepping <= wall, rate from stepping)")
PY
[ "$fail" -eq 0 ] && echo "-o refusals, the last history row and the timings are right"
exit "$fail"
