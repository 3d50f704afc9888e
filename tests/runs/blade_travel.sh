#!/usr/bin/env bash
# blade.travel ends a microbond run whose [stop] gives no displacement: the
# blade stops at its travel, and a [stop] displacement beyond it is refused
# before anything is written.
set -u
debond=$1; root=$2
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
"$debond" --threads 1 run "$root/tests/runs/microbond-coarse.toml" -o "$tmp/run" \
  --set stop.displacement=0 --set blade.travel=0.5e-6 > "$tmp/log" 2>&1 ||
  { cat "$tmp/log"; echo "run failed"; exit 1; }
/usr/bin/python3 - "$tmp/run" <<'PY'
import json, sys
d = json.load(open(f"{sys.argv[1]}/summary.json"))["results"]["final_displacement_m"]
assert 0.5e-6 <= d < 0.51e-6, f"the blade stopped at {d} m, not at its 0.5 um travel"
print(f"blade stopped at {d * 1e6:.4f} um")
PY
[ $? -eq 0 ] || exit 1
"$debond" --threads 1 run "$root/tests/runs/microbond-coarse.toml" -o "$tmp/long" \
  --set stop.displacement=2e-6 --set blade.travel=1e-6 > "$tmp/log2" 2>&1
rc=$?
[ $rc -eq 2 ] || { cat "$tmp/log2"; echo "exit code $rc, expected 2"; exit 1; }
grep -q "exceeds blade.travel" "$tmp/log2" || { cat "$tmp/log2"; echo "no message"; exit 1; }
[ ! -e "$tmp/long" ] || { echo "a refused run wrote $tmp/long"; exit 1; }
echo "a displacement beyond the travel is refused"
