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
# The study plots read the run as it is written: one table line whose IFSS is
# F_max / (pi d_f L_e) from the run's own summary.
if /usr/bin/python3 -c 'import matplotlib' 2> /dev/null; then
  /usr/bin/python3 "$root/scripts/microbond3d_plots.py" "$tmp/r" --out-dir "$tmp/plots" \
    > "$tmp/plots.out" 2>&1 || { cat "$tmp/plots.out"; fail "microbond3d_plots.py on the run"; }
  /usr/bin/python3 - "$tmp/r/summary.json" "$tmp/plots.out" <<'PY' || fail "microbond3d_plots.py table"
import json, math, sys
m = json.load(open(sys.argv[1]))["results"]["microbond"]
row = open(sys.argv[2]).read().split("\n")[1].split(",")
ifss = abs(m["F_max_N"]) / (math.pi * 2 * m["fibre_radius_m"] * m["embedded_length_m"]) / 1e6
assert abs(float(row[1]) - 80) < 1e-9, row
assert abs(float(row[4]) - ifss) < 1e-5 * ifss and abs(ifss - m["IFSS_MPa"]) < 1e-9 * ifss, row
PY
fi
# With [thermal] (cooling from cure, the epoxy shrinking onto the glass) the
# run measures the radial pressure on the fibre before loading, compressive,
# and writes mu_i p pi d_f L_e beside it (mu_i the glass/epoxy contact's
# friction, the smaller of the two materials' 0.5).
cat > "$tmp/thermal.toml" <<EOF
include = ["$scen"]
[thermal]
delta_T = -100
increments = 5
relax_steps = 500
[blade]
travel = "0.3 um"
EOF
"$debond" --threads 1 run "$tmp/thermal.toml" -o "$tmp/t" > "$tmp/t.log" 2>&1 ||
  { cat "$tmp/t.log"; fail "the thermal 3D microbond run"; }
python3 - "$tmp/t/summary.json" "$tmp/r/summary.json" <<'PY' || fail "the thermal microbond's residual pressure"
import json, math, sys
m = json.load(open(sys.argv[1]))["results"]["microbond"]
p = m["p_residual_MPa"] * 1e6
# Compressive and at least 3 % of the Lame thick-cylinder estimate (6.7 MPa
# for r_f 14.17 um in R_m 25.4 um, E_m 2.8 GPa, nu_m 0.35, d(alpha) dT 5.5e-3):
# the coarse interface carries the pressure through a few dozen bonds.
assert p > 0.2e6, m
assert m["interface_friction"] == 0.5, m
est = 0.5 * p * math.pi * 2 * 14.17e-6 * 80e-6
assert abs(m["friction_estimate_N"] / est - 1) < 1e-9, (m["friction_estimate_N"], est)
assert json.load(open(sys.argv[2]))["results"]["microbond"]["p_residual_MPa"] is None
print(f"p_residual {p / 1e6:.4g} MPa, mu p pi d L_e {est:.4g} N")
PY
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
