#!/usr/bin/env bash
# Bad input: exit code 2, a message naming file and key, no run folder.
set -u
debond=$1; root=$2
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
printf 'name = "x"\n[specimen]\nradius_mn = 1e-6\n' > "$tmp/bad.toml"
"$debond" run "$tmp/bad.toml" -o "$tmp/out" > "$tmp/log" 2>&1
rc=$?
[ $rc -eq 2 ] || { echo "exit code $rc, expected 2"; cat "$tmp/log"; exit 1; }
grep -q "bad.toml:3" "$tmp/log" || { echo "no file:line in the message"; cat "$tmp/log"; exit 1; }
grep -q "radius_min" "$tmp/log" || { echo "no suggestion in the message"; cat "$tmp/log"; exit 1; }
[ -e "$tmp/out" ] && { echo "a run folder was left behind"; exit 1; }
# An existing explicit output folder is refused without --force.
mkdir "$tmp/exists"
"$debond" run "$root/tests/runs/microbond-coarse.toml" -o "$tmp/exists" --set stop.displacement=0.1e-6 > "$tmp/log2" 2>&1
rc=$?
[ $rc -eq 2 ] || { echo "existing folder: exit code $rc, expected 2"; cat "$tmp/log2"; exit 1; }
[ -z "$(ls -A "$tmp/exists")" ] || { echo "existing folder was written into"; exit 1; }
# A FIFO passes the command line's "existing file" test; the reader refuses it
# instead of waiting for a writer forever.
mkfifo "$tmp/pipe.toml"
timeout 20 "$debond" check "$tmp/pipe.toml" > "$tmp/log3" 2>&1
rc=$?
[ $rc -eq 2 ] || { echo "FIFO scenario: exit code $rc, expected 2"; cat "$tmp/log3"; exit 1; }
grep -q "pipe.toml' is not a regular file" "$tmp/log3" || { echo "FIFO: no clear message"; cat "$tmp/log3"; exit 1; }
# What only building the specimen finds (a group region that holds no
# particle): check refuses it as run does, both naming file:line and key.
empty="$root/tests/scenario/bad/group_region_empty.toml"
where="group_region_empty.toml:10:[0-9]*: group\[0\]\.region: group 'fibre' holds no particles"
"$debond" check "$empty" > "$tmp/log4" 2>&1
rc=$?
[ $rc -eq 2 ] || { echo "check, empty group: exit code $rc, expected 2"; cat "$tmp/log4"; exit 1; }
grep -q "$where" "$tmp/log4" || { echo "check, empty group: no file:line and key"; cat "$tmp/log4"; exit 1; }
"$debond" run "$empty" -o "$tmp/empty" > "$tmp/log5" 2>&1
rc=$?
[ $rc -eq 2 ] || { echo "run, empty group: exit code $rc, expected 2"; cat "$tmp/log5"; exit 1; }
grep -q "$where" "$tmp/log5" || { echo "run, empty group: no file:line and key"; cat "$tmp/log5"; exit 1; }
[ -e "$tmp/empty" ] && { echo "a run folder was left behind for the empty group"; exit 1; }
echo "bad input refused with exit 2, nothing written"
