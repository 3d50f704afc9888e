#!/usr/bin/env bash
# Every scenario shipped in the project, 2D and 3D, passes `debond check`
# (which builds each specimen, as `run` does); calibration target files are
# not scenarios and are read by their own tests. The checks run side by side,
# one per core.
set -u
debond=$1; root=$2
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
files=()
for f in "$root"/scenarios/*.toml "$root"/scenarios/paper/*.toml "$root"/scenarios/3d/*.toml \
         "$root"/scenarios/calibration/*.toml; do
  [ -f "$f" ] || continue
  case "$f" in *-targets.toml) continue ;; esac
  files+=("$f")
done
[ ${#files[@]} -gt 0 ] || { echo "no shipped scenario found"; exit 1; }
export debond tmp
printf '%s\0' "${files[@]}" | xargs -0 -n 1 -P "$(nproc)" bash -c '
  log="$tmp/$(echo "$1" | tr / _).log"
  OMP_NUM_THREADS=1 "$debond" check "$1" > /dev/null 2> "$log" || { echo "FAILED: $1"; cat "$log"; exit 1; }
' _
status=$?
echo "checked ${#files[@]} scenarios"
exit $status
