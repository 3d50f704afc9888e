#!/usr/bin/env bash
# I/O failures end a command with a message and an exit code, never a
# signal: a checkpoint or a picture that cannot be written midway (exit 1),
# a history.csv removed or cut short before `debond resume`, and a run
# folder name with a NUL byte (exit 2).
# The writes are made to fail by a folder standing where the temporary file
# goes, which works for every user (root ignores read-only permissions).
set -u
debond=$(cd "$(dirname "$1")" && pwd)/$(basename "$1"); root=$2
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
scenario="$root/tests/runs/microbond-coarse.toml"
fail=0
# Start a run in the background and wait for its first file.
start() {
  "$debond" --threads 1 run "$scenario" -o "$tmp/$1" --set stop.displacement="$2" \
    --set output.checkpoint_every=300 > "$tmp/$1.out" 2> "$tmp/$1.err" &
  pid=$!
  for _ in $(seq 1 600); do [ -f "$tmp/$1/$3" ] && break; sleep 0.02; done
}
expect() {  # what, exit code, expected code, stderr file, word
  if [ "$2" -ne "$3" ] || ! grep -q "$5" "$4"; then
    echo "$1: exit $2 (expected $3 with '$5' in the message):"; cat "$4"; fail=1
  fi
}

start ckpt "3 um" start.png
# The run may be writing its first checkpoint (its own .tmp file) at this
# moment: retry until the folder stands in its way.
for _ in $(seq 1 2000); do mkdir "$tmp/ckpt/checkpoint.dbw.tmp" 2> /dev/null && break; sleep 0.002; done
wait "$pid"; rc=$?
expect "checkpoint cannot be written" "$rc" 1 "$tmp/ckpt.err" "checkpoint.dbw.tmp"

start picture "1 um" history.csv
mkdir "$tmp/picture/stage3-end.png.tmp"
wait "$pid"; rc=$?
expect "end picture cannot be written" "$rc" 1 "$tmp/picture.err" "stage3-end.png.tmp"

# A killed run with a checkpoint, then its history.csv removed or cut short.
start killed "10 um" checkpoint.dbw
sleep 0.3
kill -9 "$pid" 2> /dev/null; wait "$pid" 2> /dev/null
[ -f "$tmp/killed/checkpoint.dbw" ] || { echo "no checkpoint written"; exit 1; }
cp "$tmp/killed/history.csv" "$tmp/history.csv"
rm "$tmp/killed/history.csv"
"$debond" --threads 1 resume "$tmp/killed" > /dev/null 2> "$tmp/err"; rc=$?
expect "history.csv removed" "$rc" 2 "$tmp/err" "history.csv"
head -c 200 "$tmp/history.csv" > "$tmp/killed/history.csv"
"$debond" --threads 1 resume "$tmp/killed" > /dev/null 2> "$tmp/err"; rc=$?
expect "history.csv cut short" "$rc" 2 "$tmp/err" "history.csv"
[ -f "$tmp/killed/summary.json" ] && { echo "a refused resume wrote summary.json"; fail=1; }
# A scenario name with a NUL byte (TOML "\u0000"): the run folder runs/<name>
# would be cut short at it by mkdir; refused before anything is made.
printf 'name = "bad\\u0000name"\ninclude = ["%s"]\n' "$scenario" > "$tmp/nul.toml"
(cd "$tmp" && "$debond" --threads 1 run nul.toml > /dev/null 2> "$tmp/err"); rc=$?
expect "run folder name with a NUL byte" "$rc" 2 "$tmp/err" "NUL"
[ -e "$tmp/runs/bad" ] && { echo "a folder cut at the NUL byte was made"; fail=1; }
[ "$fail" -eq 0 ] && echo "every I/O failure ended with a message and its exit code"
exit "$fail"
