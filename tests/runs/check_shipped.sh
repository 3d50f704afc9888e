#!/usr/bin/env bash
# Every scenario shipped in the project passes `debond check`.
set -u
debond=$1; root=$2
status=0; count=0
for f in "$root"/scenarios/*.toml "$root"/scenarios/paper/*.toml "$root"/scenarios/calibration/*.toml; do
  [ -f "$f" ] || continue
  case "$f" in */calibration/*-targets.toml) continue ;; esac
  count=$((count + 1))
  if ! "$debond" check "$f" > /dev/null 2> /tmp/debond-check.$$; then
    echo "FAILED: $f"; cat /tmp/debond-check.$$; status=1
  fi
done
rm -f /tmp/debond-check.$$
echo "checked $count scenarios"
[ "$count" -gt 0 ] || status=1
exit $status
