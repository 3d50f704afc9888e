#!/usr/bin/env bash
# A specimen loaded from a file (specimen.kind = "file") reports the packing
# statistics of its discs: the porosity over their bounding box (for a
# rectangle, the region it was packed in) and the mean coordination, the same
# as the run that packed it printed, and its bonded coordination.
set -u
debond=$1; root=$2
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
cat > "$tmp/packed.toml" <<'TOML'
name = "packed"
include = ["MATERIALS/epoxy.toml"]
[[group]]
name = "matrix"
material = "epoxy"
[specimen]
kind = "random"
region = { shape = "rectangle", min = [0, 0], max = ["40 um", "30 um"] }
[stop]
steps = 2
TOML
sed -i "s#MATERIALS#$root/scenarios/materials#" "$tmp/packed.toml"
"$debond" --threads 1 run "$tmp/packed.toml" -o "$tmp/a" > "$tmp/a.log" 2>&1 || { cat "$tmp/a.log"; echo "packing run failed"; exit 1; }
# The saved specimen fixes materials, groups and bonds: the scenario gives none.
cat > "$tmp/loaded.toml" <<TOML
name = "loaded"
[specimen]
kind = "file"
file = "$tmp/a/specimen.dbw"
[stop]
steps = 2
TOML
"$debond" --threads 1 run "$tmp/loaded.toml" -o "$tmp/b" > "$tmp/b.log" 2>&1 || { cat "$tmp/b.log"; echo "file run failed"; exit 1; }
packed=$(grep -m1 'particles:' "$tmp/a.log")
loaded=$(grep -m1 'particles:' "$tmp/b.log")
echo "packed: $packed"
echo "loaded: $loaded"
field() { sed -n "s/.*$1 \([0-9.]*\).*/\1/p" <<< "$2"; }
pa=$(field porosity "$packed"); pb=$(field porosity "$loaded")
ca=$(field coordination "$packed"); cb=$(field coordination "$loaded")
[ -n "$pb" ] && [ -n "$cb" ] || { echo "no porosity or coordination printed for the loaded specimen"; exit 1; }
# The discs touch the rectangle's sides (within the 1e-3 r_min contact
# tolerance), so the bounding box is the rectangle to 1e-3 um: same porosity
# to the printed digits; same discs, same contacts, same coordination.
awk -v a="$pa" -v b="$pb" 'BEGIN { exit !(a - b < 0.0015 && b - a < 0.0015 && b > 0.05) }' ||
  { echo "porosity of the loaded specimen $pb, packed $pa"; exit 1; }
[ "$ca" = "$cb" ] || { echo "coordination of the loaded specimen $cb, packed $ca"; exit 1; }
grep -q "(bonds)" <<< "$loaded" || { echo "no bonded coordination printed"; exit 1; }
bonded=$(sed -n 's/.*, \([0-9.]*\) (bonds).*/\1/p' <<< "$loaded")
awk -v b="$bonded" 'BEGIN { exit !(b > 3) }' || { echo "bonded coordination $bonded"; exit 1; }
echo "ok"
