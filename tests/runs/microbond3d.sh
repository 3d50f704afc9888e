#!/usr/bin/env bash
# The 3D microbond (quarter model) on a coarse specimen: the run writes the
# microbond's history columns and summary; the blade force rises; the first
# damaged bond is an interface bond or one next to a blade's edge; the IFSS
# is finite and positive and equals F_max / (pi d_f L_e); the held end's
# reaction balances the blade force (tests/runs/microbond3d_check.py); the
# frictionless symmetry walls carry no x-force; the interface pictures, shear
# profiles and the shear-lag comparison are written. Bad [microbond] input is exit 2 at file:line.
set -u
debond=$1; root=$2
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAILED: $*"; exit 1; }
scen="$root/tests/runs/microbond3d-coarse.toml"
# One thread: the results do not depend on the count, and on a loaded
# machine a second thread waits at every step.
"$debond" --threads 1 run "$scen" -o "$tmp/r" > "$tmp/r.log" 2>&1 || { cat "$tmp/r.log"; fail "the 3D microbond run"; }
for f in summary.json history.csv start.png stage3-end.png scenario.toml; do
  [ -f "$tmp/r/$f" ] || fail "the 3D microbond run wrote no $f"
done
# The materials are the 3D-calibrated ones (scenarios/materials/3d): the
# 3D glass's contact modulus, not the 2D file's.
grep -q "151.4528e9\|1.514528e+11\|151452800000" "$tmp/r/scenario.toml" ||
  fail "the run does not use the 3D glass: $(grep -n contact_modulus "$tmp/r/scenario.toml")"
python3 "$root/tests/runs/microbond3d_check.py" "$tmp/r" || fail "3D microbond physics"
for f in shear-profile-elastic.csv stage3-end-interface.png stage3-end-shear.csv; do
  [ -f "$tmp/r/$f" ] || fail "the 3D microbond run wrote no $f"
done
# Bad input: a [microbond] key out of range, at its line, exit 2, nothing written.
"$debond" run "$scen" --set microbond.droplet_height="10 um" -o "$tmp/bad" > "$tmp/bad.log" 2>&1
[ $? -eq 2 ] || fail "droplet_height below fibre_radius: exit $?"
grep -q "droplet_height" "$tmp/bad.log" || fail "no droplet_height error: $(cat "$tmp/bad.log")"
[ ! -e "$tmp/bad" ] || fail "a refused run wrote its folder"
"$debond" run "$scen" --set microbond.symmetry=half -o "$tmp/bad2" > "$tmp/bad2.log" 2>&1
[ $? -eq 2 ] || fail "symmetry = half: exit $?"
"$debond" run "$scen" --set microbond.fibre_sphere_radius_max="8 um" -o "$tmp/bad3" > "$tmp/bad3.log" 2>&1
[ $? -eq 2 ] || fail "fibre_sphere_radius_max above r_f / 2: exit $?"
grep -q "command line>:1:.*fibre_sphere_radius_max" "$tmp/bad3.log" ||
  fail "no file:line fibre_sphere_radius_max error: $(cat "$tmp/bad3.log")"
echo "ok"
