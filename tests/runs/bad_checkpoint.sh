#!/usr/bin/env bash
# `debond resume` refuses a checkpoint whose checksum is valid but whose run
# state is not (tags outside the specimen, absurd counts, a negative step,
# numbers that are not finite): exit 2 with a message naming the file, no
# signal, nothing written.
set -u
debond=$1; root=$2
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
scenario="$root/tests/runs/microbond-coarse.toml"
edit="$root/tests/runs/edit_checkpoint.py"
"$debond" --threads 1 run "$scenario" -o "$tmp/run" --set stop.displacement="10 um" \
  --set output.checkpoint_every=300 > /dev/null 2>&1 &
pid=$!
for _ in $(seq 1 600); do
  [ -f "$tmp/run/checkpoint.dbw" ] && break
  sleep 0.05
done
sleep 0.3
kill -9 "$pid" 2> /dev/null; wait "$pid" 2> /dev/null
[ -f "$tmp/run/checkpoint.dbw" ] || { echo "no checkpoint written"; exit 1; }
cp "$tmp/run/checkpoint.dbw" "$tmp/good.dbw"
cp "$tmp/run/history.csv" "$tmp/good.csv"
fail=0
# Each case: a description, the edit of the text lines, a word the message must contain.
check() {
  local what=$1 expr=$2 word=$3
  cp "$tmp/good.dbw" "$tmp/run/checkpoint.dbw"
  cp "$tmp/good.csv" "$tmp/run/history.csv"
  /usr/bin/python3 "$edit" "$tmp/run/checkpoint.dbw" "$expr" || { echo "$what: edit failed"; fail=1; return; }
  "$debond" --threads 1 resume "$tmp/run" > "$tmp/out" 2> "$tmp/err"
  local rc=$?
  if [ "$rc" -ne 2 ] || ! grep -q "checkpoint.dbw" "$tmp/err" || ! grep -q "$word" "$tmp/err"; then
    echo "$what: exit $rc (expected 2 naming the file and '$word'):"; cat "$tmp/err"; fail=1
  fi
  [ -f "$tmp/run/summary.json" ] && { echo "$what: summary.json written"; fail=1; }
}
check "held tag outside the specimen" '[lines[0], lines[1], "1 4000000000"] + lines[3:]' "held tag"
check "driven tag outside the specimen" '[lines[0], "2 5 99999"] + lines[2:]' "driven tag"
check "absurd driven count" '[lines[0], "999999999999 1"] + lines[2:]' "driven count"
check "absurd picture count" 'lines[:4] + ["123456789012"] + lines[5:]' "picture count"
check "negative step" '[" ".join(["-7"] + lines[0].split()[1:])] + lines[1:]' "negative step"
check "start position not finite" 'lines[:3] + [lines[3].replace(" ", " nan ", 1)] + lines[4:]' "start"
check "start count of another specimen" 'lines[:3] + ["3 0 0 1 1 2 2"] + lines[4:]' "start positions"
check "blade beyond the walls" '[" ".join(lines[0].split()[:12] + ["40"] + lines[0].split()[13:])] + lines[1:]' "blade wall"
check "wall time not finite" '[" ".join(lines[0].split()[:11] + ["inf"] + lines[0].split()[12:])] + lines[1:]' "first line"
# The unedited checkpoint still resumes.
cp "$tmp/good.dbw" "$tmp/run/checkpoint.dbw"; cp "$tmp/good.csv" "$tmp/run/history.csv"
/usr/bin/python3 "$edit" "$tmp/run/checkpoint.dbw" 'lines' || fail=1
"$debond" --threads 1 resume "$tmp/run" > /dev/null 2>&1 || { echo "the re-sealed, unedited checkpoint does not resume"; fail=1; }
[ "$fail" -eq 0 ] && echo "every edited run state refused with exit 2"
exit "$fail"
