#!/usr/bin/env bash
# The 3D microbond (quarter model) on a coarse specimen: the run writes the
# microbond's history columns and summary; the blade force rises; the first
# damaged bond is an interface bond or one next to a blade's edge; the IFSS
# is finite and positive and equals F_max / (pi d_f L_e); the held end
# pulls against the blade; the frictionless
# symmetry walls carry no x-force. Bad [microbond] input is exit 2 at file:line.
set -u
debond=$1; root=$2
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAILED: $*"; exit 1; }
scen="$root/tests/runs/microbond3d-coarse.toml"
"$debond" --threads 2 run "$scen" -o "$tmp/r" > "$tmp/r.log" 2>&1 || { cat "$tmp/r.log"; fail "the 3D microbond run"; }
for f in summary.json history.csv start.png stage3-end.png scenario.toml; do
  [ -f "$tmp/r/$f" ] || fail "the 3D microbond run wrote no $f"
done
python3 - "$tmp/r" <<'PY' || fail "3D microbond physics"
import csv, json, math, sys
d = sys.argv[1]
s = json.load(open(d + "/summary.json"))
m = s["results"]["microbond"]
rows = list(csv.DictReader(open(d + "/history.csv")))
f = [float(r["blade_force_x_N"]) for r in rows]
u = [float(r["blade_disp_m"]) for r in rows]
held = [float(r["held_reaction_x_N"]) for r in rows]
assert m["force_factor"] == 4 and m["symmetry"] == "quarter", m
# The force rises: positive peak, well above the start's.
assert m["F_max_N"] > 0 and abs(f[0]) < 0.05 * m["F_max_N"], (f[0], m["F_max_N"])
n = len(f)
assert sum(f[n // 3: n // 2]) / (n // 2 - n // 3) > sum(f[:n // 6]) / (n // 6), "no rise"
# IFSS = F_max / (pi d_f L_e), finite and positive.
rf, le = 14.17e-6, 120e-6
ifss = m["F_max_N"] / (math.pi * 2 * rf * le) / 1e6
assert math.isfinite(m["IFSS_MPa"]) and m["IFSS_MPa"] > 0, m
assert abs(m["IFSS_MPa"] / ifss - 1) < 1e-9, (m["IFSS_MPa"], ifss)
# The first damage: an interface bond, or a matrix bond within 3 sphere
# diameters (the largest, 7 um) of a blade's edge.
fd = m.get("first_damage")
assert fd is not None, "no bond yielded or broke"
assert "interface" in fd["kinds"] or fd["distance_to_blade_edge_m"] < 21e-6, fd
# The held end's reaction is written beside the blade force; on this coarse
# fibre (a few spheres across) it does not yet balance the blade force
# (docs/virtual-tests.md, "The microbond test in 3D"), so it is only checked
# to pull against the blade at some time.
assert min(held) < 0, "the held end never resists the blade"
# The symmetry walls are frictionless: no x-force.
for w in ("symmetry_y", "symmetry_z"):
    fx = max(abs(float(r[f"wall_{w}_fx_N"])) for r in rows)
    assert fx <= 1e-9 * m["F_max_N"], (w, fx)
print(f"F_max {m['F_max_N']:.4g} N, IFSS {m['IFSS_MPa']:.4g} MPa, "
      f"first damage {fd}")
PY
# Bad input: a [microbond] key out of range, at its line, exit 2, nothing written.
"$debond" run "$scen" --set microbond.droplet_height="10 um" -o "$tmp/bad" > "$tmp/bad.log" 2>&1
[ $? -eq 2 ] || fail "droplet_height below fibre_radius: exit $?"
grep -q "droplet_height" "$tmp/bad.log" || fail "no droplet_height error: $(cat "$tmp/bad.log")"
[ ! -e "$tmp/bad" ] || fail "a refused run wrote its folder"
"$debond" run "$scen" --set microbond.symmetry=half -o "$tmp/bad2" > "$tmp/bad2.log" 2>&1
[ $? -eq 2 ] || fail "symmetry = half: exit $?"
echo "ok"
