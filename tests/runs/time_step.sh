#!/usr/bin/env bash
# A fixed time step far above the stable one is refused before anything is
# run or written (exit 2, naming the key); one just above the estimate runs
# with a single warning.
set -u
debond=$1; root=$2
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
scenario="$root/tests/runs/microbond-coarse.toml"
fail=0
"$debond" --threads 1 run "$scenario" -o "$tmp/far" --set world.time_step.fixed="1 ms" > "$tmp/out" 2> "$tmp/err"; rc=$?
if [ "$rc" -ne 2 ] || ! grep -q "world.time_step.fixed" "$tmp/err" || ! grep -q "stability limit" "$tmp/err"; then
  echo "time_step.fixed = 1 ms: exit $rc, expected 2 naming world.time_step.fixed:"; cat "$tmp/err"; fail=1
fi
[ -e "$tmp/far" ] && { echo "the refused run made its folder"; fail=1; }
# The coarse specimen's estimate is 2.65e-9 s (its safety-0.5 step is 1.32e-9 s):
# 3e-9 s lies between the estimate and the limit.
"$debond" --threads 1 run "$scenario" -o "$tmp/near" --set world.time_step.fixed="3e-9 s" \
  --set stop.steps=300 > "$tmp/out" 2> "$tmp/err"; rc=$?
warnings=$(grep -c "warning: world.time_step.fixed" "$tmp/err")
if [ "$rc" -ne 0 ] || [ "$warnings" -ne 1 ]; then
  echo "time_step.fixed = 3e-9 s: exit $rc with $warnings warnings, expected 0 with one:"; cat "$tmp/err"; fail=1
fi
[ "$fail" -eq 0 ] && echo "fixed time steps: refused above the limit, warned once above the estimate"
exit "$fail"
