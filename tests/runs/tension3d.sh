#!/usr/bin/env bash
# `debond tension` on a 3D scenario (world.dimension = 3): the sphere world's
# test writes the 2D command's files, tension.csv with the lateral strain in
# y and in z, and summary.json with dimension 3, both Poisson's ratios, their
# mean and the cross-section.
set -u
debond=$1; root=$2
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAILED: $*"; exit 1; }
"$debond" --threads 1 tension "$root/scenarios/3d/tension.toml" -o "$tmp/t" --strain 0.001 \
  --ramp-strain 3e-4 > "$tmp/t.log" 2>&1 || { cat "$tmp/t.log"; fail "3D tension test"; }
for f in tension.csv summary.json end.png end.svg scenario.toml; do
  [ -f "$tmp/t/$f" ] || fail "the 3D tension test wrote no $f"
done
head -1 "$tmp/t/tension.csv" |
  grep -q '^time_s,step,strain,stress_Pa,axial_strain_middle,lateral_strain_middle,lateral_strain_z_middle,' ||
  fail "tension.csv header: $(head -1 "$tmp/t/tension.csv")"
for k in '"dimension": 3' '"poisson_y": ' '"poisson_z": ' '"area_m2": 1' '"modulus_Pa": '; do
  grep -q "$k" "$tmp/t/summary.json" || fail "summary.json has no $k"
done
# The bar is 10 um x 10 um: the stress is the grip force over 1e-10 m^2, and
# the modulus is positive and finite.
python3 - "$tmp/t/summary.json" <<'PY' || fail "summary figures"
import json, math, sys
r = json.load(open(sys.argv[1]))["results"]
assert abs(r["area_m2"] / 1e-10 - 1) < 1e-9, r["area_m2"]
assert r["modulus_Pa"] > 0 and math.isfinite(r["modulus_Pa"]), r["modulus_Pa"]
assert abs(r["poisson"] - 0.5 * (r["poisson_y"] + r["poisson_z"])) < 1e-12, r
PY
grep -q 'nu = .* (y .*, z .*)' "$tmp/t.log" || fail "the summary line names no nu in y and z"
echo "ok"
