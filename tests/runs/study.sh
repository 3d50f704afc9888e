#!/usr/bin/env bash
# `debond study` (docs/studies.md): the shipped studies are valid and a grid
# is the product of its arrays; three short runs at two at a time give one
# summary.csv row per run with its override's value; running it again
# redoes nothing; a second study on a folder in use starts nothing; a run
# left with a checkpoint and no summary is resumed; a failing run is
# reported with its log and the study exits 1 after the others finished;
# bad study files exit 2 with file:line and write nothing.
set -u
debond=$(cd "$(dirname "$1")" && pwd)/$(basename "$1"); root=$2
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
scenario="$root/tests/runs/microbond-coarse.toml"
fail=0
bad() { echo "FAIL: $*"; fail=1; }

# 0. The shipped studies are valid; a grid is the product of its arrays,
#    the last key varying fastest; a dry run writes nothing.
# (From another folder: scenario paths are relative to the study file.)
for f in "$root"/studies/*.toml "$root/tests/runs/study-small.toml"; do
  (cd "$tmp" && "$debond" study "$f" --dry-run -o "$tmp/dry") > "$tmp/dry.out" 2>&1 || { bad "$f: exit $?"; cat "$tmp/dry.out"; }
  [ "$(grep -c '^  start ' "$tmp/dry.out")" -ge 2 ] || { bad "$f lists no runs"; cat "$tmp/dry.out"; }
done
printf 'scenario = "%s"\n[grid]\n"world.density_scale" = [100, 200]\n"stop.displacement" = ["1 um", "2 um", "3 um"]\n' \
  "$scenario" > "$tmp/product.toml"
"$debond" study "$tmp/product.toml" --dry-run -o "$tmp/dry" > "$tmp/dry.out" 2>&1 || bad "product: exit $?"
names=$(sed -n 's/^  start    \([^:]*\):.*/\1/p' "$tmp/dry.out" | tr '\n' ' ')
want="density_scale-100_displacement-1um density_scale-100_displacement-2um density_scale-100_displacement-3um density_scale-200_displacement-1um density_scale-200_displacement-2um density_scale-200_displacement-3um "
[ "$names" = "$want" ] || bad "grid runs: '$names', expected '$want'"
[ -e "$tmp/dry" ] && bad "a dry run made the study folder"

# 1. Three runs, two at a time.
cat > "$tmp/grid.toml" <<EOT
name = "grid"
scenario = "$scenario"
set = ["output.checkpoint_every=200"]
[grid]
"stop.displacement" = ["1 um", "1.2 um", "1.4 um"]
EOT
out="$tmp/out"
"$debond" study "$tmp/grid.toml" -o "$out" --jobs 2 > "$tmp/1.out" 2>&1; rc=$?
[ "$rc" -eq 0 ] || { bad "first study: exit $rc"; cat "$tmp/1.out"; }
[ "$(wc -l < "$out/summary.csv")" -eq 4 ] || bad "summary.csv has not 1 + 3 lines: $(cat "$out/summary.csv")"
/usr/bin/python3 - "$out/summary.csv" <<'EOT' || fail=1
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
want = {"displacement-1um": "1 um", "displacement-1.2um": "1.2 um", "displacement-1.4um": "1.4 um"}
got = {r["run"]: r["stop.displacement"] for r in rows}
if got != want: sys.exit(f"FAIL: runs and overrides {got}, expected {want}")
for r in rows:
    if r["status"] != "completed" or float(r["results.peak_force_x_N"]) <= 0:
        sys.exit(f"FAIL: row {r['run']}: status {r['status']}, peak {r['results.peak_force_x_N']}")
EOT
for r in displacement-1um displacement-1.2um displacement-1.4um; do
  [ -s "$out/$r/run.log" ] || bad "$r has no run.log"
done
if /usr/bin/python3 -c "import matplotlib" 2> /dev/null; then
  [ -s "$out/curves.png" ] || bad "no curves.png"
fi
ls "$out"/*.tmp* > /dev/null 2>&1 && bad "temporary files left: $(ls "$out")"

# 2. Again: nothing is redone.
stamp=$(stat -c %Y.%N "$out"/*/history.csv "$out"/*/run.log | md5sum)
"$debond" study "$tmp/grid.toml" -o "$out" --jobs 2 > "$tmp/2.out" 2>&1; rc=$?
[ "$rc" -eq 0 ] || { bad "second study: exit $rc"; cat "$tmp/2.out"; }
grep -q "3 done earlier, 0 to resume, 0 to start" "$tmp/2.out" || { bad "rerun did not skip"; cat "$tmp/2.out"; }
grep -Eq "^  (start|resume) " "$tmp/2.out" && bad "rerun started a run"
[ "$stamp" = "$(stat -c %Y.%N "$out"/*/history.csv "$out"/*/run.log | md5sum)" ] || bad "rerun touched a finished run"

# 2b. One study at a time in a folder: while another holds it, exit 1, nothing started.
if command -v flock > /dev/null; then
  flock -o "$out/.study.lock" sleep 5 &
  holder=$!
  sleep 0.3
  "$debond" study "$tmp/grid.toml" -o "$out" > "$tmp/2b.out" 2>&1; rc=$?
  [ "$rc" -eq 1 ] && grep -q "another study" "$tmp/2b.out" || { bad "a held folder: exit $rc"; cat "$tmp/2b.out"; }
  kill "$holder" 2> /dev/null; wait "$holder" 2> /dev/null
fi

# 3. A fourth value, its run killed after a checkpoint: the study resumes it.
sed -i 's/"1.4 um"\]/"1.4 um", "2 um"]/' "$tmp/grid.toml"
killed="$out/displacement-2um"
"$debond" run "$scenario" -o "$killed" --threads 1 --set output.checkpoint_every=200 \
  --set 'stop.displacement="2 um"' > /dev/null 2>&1 &
pid=$!
for _ in $(seq 1 600); do
  [ -f "$killed/checkpoint.dbw" ] && [ "$(wc -l < "$killed/history.csv" 2> /dev/null || echo 0)" -gt 30 ] && break
  sleep 0.05
done
kill -9 "$pid" 2> /dev/null; wait "$pid" 2> /dev/null
if [ -f "$killed/summary.json" ] || [ ! -f "$killed/checkpoint.dbw" ]; then
  bad "could not stop a run between a checkpoint and its end; nothing tested"
else
  "$debond" study "$tmp/grid.toml" -o "$out" --jobs 2 > "$tmp/3.out" 2>&1; rc=$?
  [ "$rc" -eq 0 ] || { bad "resuming study: exit $rc"; cat "$tmp/3.out"; }
  grep -q "3 done earlier, 1 to resume, 0 to start" "$tmp/3.out" || { bad "no resume planned"; cat "$tmp/3.out"; }
  grep -q "^  resume  displacement-2um" "$tmp/3.out" || bad "the killed run was not resumed"
  grep -q '"status": "completed"' "$killed/summary.json" || bad "the resumed run did not complete"
  [ "$(wc -l < "$out/summary.csv")" -eq 5 ] || bad "summary.csv not rewritten with 4 rows"
fi

# 4. A failing run: reported with its log; the other finishes; exit 1.
cat > "$tmp/fail.toml" <<EOT
scenario = "$scenario"
[[variant]]
name = "good"
set = ['stop.displacement="1 um"']
[[variant]]
name = "too-large-step"
set = ['world.time_step.fixed="1 ms"']
EOT
"$debond" study "$tmp/fail.toml" -o "$tmp/fail" --jobs 2 > "$tmp/4.out" 2> "$tmp/4.err"; rc=$?
[ "$rc" -eq 1 ] || { bad "failing study: exit $rc, expected 1"; cat "$tmp/4.out" "$tmp/4.err"; }
log=$(sed -n 's/^  too-large-step: //p' "$tmp/4.err")
[ -n "$log" ] && [ -s "$log" ] || { bad "the failure names no log that exists ('$log')"; cat "$tmp/4.err"; }
grep -q '"status": "completed"' "$tmp/fail/good/summary.json" 2> /dev/null || bad "the good run did not finish"

# 5. Bad study files: exit 2, file:line, nothing written.
expect2() {  # name, expected text; the study file is $tmp/$1.toml
  "$debond" study "$tmp/$1.toml" -o "$tmp/bad-$1" > "$tmp/$1.out" 2>&1; local rc=$?
  if [ "$rc" -ne 2 ] || ! grep -qF "$2" "$tmp/$1.out"; then
    bad "$1: exit $rc (expected 2 with '$2'):"; cat "$tmp/$1.out"
  fi
  [ -e "$tmp/bad-$1" ] && bad "$1: the study folder was made"
}
printf 'scenario = "%s"\nscenrios = ["a.toml"]\n' "$scenario" > "$tmp/unknown.toml"
expect2 unknown "unknown.toml:2:1: scenrios: unknown key 'scenrios' at the top level; did you mean 'scenarios'?"
printf '# no such file\nscenarios = ["%s", "nothere.toml"]\n' "$scenario" > "$tmp/missing.toml"
expect2 missing "missing.toml:2:$((${#scenario} + 18)): scenarios[1]: no scenario file '$tmp/nothere.toml'"
printf 'scenario = "%s"\n\n[grid]\n"stop.displacement" = ["1 um", "-1 um"]\n' "$scenario" > "$tmp/refused.toml"
expect2 refused "refused.toml:4:32: grid.stop.displacement[1] (stop.displacement): must be >= 0"
printf 'scenario = "%s"\n[[variant]]\nname = "a"\n[[variant]]\nname = "a"\n' "$scenario" > "$tmp/twice.toml"
expect2 twice "twice.toml:4:1: variant[1]: two runs named 'a'"

[ "$fail" -eq 0 ] && echo "study: table, skip on rerun, resume, failure report and bad study files all as documented"
exit "$fail"
