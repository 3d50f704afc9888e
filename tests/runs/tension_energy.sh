#!/usr/bin/env bash
# `debond tension` writes the energy ledger as `debond run` does: its columns
# in tension.csv and the energy summary in summary.json, and the ledger
# closes (the grips' work is what the springs hold plus what was lost).
set -u
debond=$1; root=$2
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
"$debond" --threads 1 tension "$root/tests/runs/tension-small.toml" -o "$tmp/run" > "$tmp/log" 2>&1 ||
  { cat "$tmp/log"; echo "tension failed"; exit 1; }
/usr/bin/python3 - "$tmp/run" <<'PY'
import csv, json, sys
run = sys.argv[1]
names = ["kinetic_J", "strain_J", "wall_work_J", "fixity_work_J", "body_work_J", "damping_J",
         "friction_J", "softening_J", "contact_formation_J", "imbalance_J"]
rows = list(csv.DictReader(open(f"{run}/tension.csv")))
for n in names:
    assert n in rows[0], f"tension.csv has no column {n}"
last = {k: float(v) for k, v in rows[-1].items()}
assert last["fixity_work_J"] > 0 and last["strain_J"] > 0, last
assert abs(last["imbalance_J"]) < 0.01 * last["fixity_work_J"], last
energy = json.load(open(f"{run}/summary.json"))["results"]["energy"]
for n in names:
    assert n in energy, f"summary.json results.energy has no {n}"
assert energy["fixity_work_J"] >= last["fixity_work_J"] > 0
assert abs(energy["imbalance_J"]) < 0.01 * energy["fixity_work_J"], energy
print(f"grip work {energy['fixity_work_J']:.4g} J, imbalance {energy['imbalance_J']:.3g} J")
PY
